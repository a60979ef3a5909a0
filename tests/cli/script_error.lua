-- A script that raises an error: the app prints file:line: message and a traceback, exit 1.
local function f()
  local x = 1
  error("boom")
end
f()
