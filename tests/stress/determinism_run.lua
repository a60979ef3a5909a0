-- The run test_determinism repeats: a 20,000-point plate (neighbour queries split over the threads from
-- this size) parameterized, a shell on it solved, and the same shell with a crack stepped (fracture); each
-- stage exported. pointshell determinism_run.lua DIR
local dir = ps.args[1]
local c = ps.shapes.plate{width = 1, height = 1, n = 20000, seed = 8}
local p = ps.parameterize(c)
p:export(dir .. "/param.vtp")
local edge = c:select(function(x) return x < -0.49 end)  -- a band: the edge clamped
local s = ps.shell(p, {E = 1e7, thickness = 0.01, nodes = 120, basis = "quadratic", nonlinear = false})
s:fix(edge, "xyz")
s:pressure(-1)
s:solve_static{}
s:export(dir .. "/shell.vtp")
local f = ps.shell(p, {E = 1e7, thickness = 0.01, density = 1000, nodes = 120, basis = "quadratic"})
f:fix(edge, "xyz")
f:pressure(-1e3)
f:fracture{threshold = 1e5, cracks = {{patch = 1, points = {{0.45, 0.5}, {0.55, 0.5}}}}}
f:run{dt = 1e-3, steps = 3}
f:export(dir .. "/fracture.vtp")
