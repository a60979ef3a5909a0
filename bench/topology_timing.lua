-- Topology-stage timing: a torus R = 2, r = 1 of N points (default 200,000) parameterized
-- with the defaults; run with --verbose to see the Morse function, its umbrella factorization, the homology
-- basis (tracing, cuts, periodic solves) and the rest, each timed.
--   pointshell --verbose bench/topology_timing.lua [N]
local n = tonumber(ps.args[1] or "200000")
local c = ps.shapes.torus{R = 2, r = 1, n = n}
local t0, c0 = ps.clock(), os.clock()
local p = ps.parameterize(c)
print(string.format("torus %d points: parameterize %.2f s wall, %.2f s cpu", n, ps.clock() - t0, os.clock() - c0))
