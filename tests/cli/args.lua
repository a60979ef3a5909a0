-- ps.args and the standard arg table hold the arguments after the script path.
assert(#ps.args == #arg)
print(string.format("args: %s %s %d", ps.args[1], arg[2], #ps.args))
