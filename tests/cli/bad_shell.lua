-- Shell requests a cloud cannot carry: each must stop with a message, not run out of
-- memory. Run as `pointshell bad_shell.lua <case>`.
local which = assert(arg[1], "usage: bad_shell.lua <case>")
local cases = {}
local function plate_param() return ps.parameterize(ps.shapes.plate{n = 2000}) end

function cases.too_many_nodes() ps.shell(plate_param(), {nodes = 2000000000}) end
function cases.tiny_spacing() ps.shell(plate_param(), {spacing = 1e-9}) end

assert(cases[which], "unknown case " .. which)()
