-- The built-in default scenario: `pointshell` with no script runs this.
-- A generated shape, no downloads; results in ./pointshell-out/.
local out = "pointshell-out"
local t0 = ps.clock()

local cloud = ps.shapes.torus{R = 2, r = 1, n = 8000, seed = 1}
print(string.format("generated a torus of %d points, spacing %.4f", cloud:count(), cloud:spacing()))
print(string.format("boundary loops: %d (a torus is closed)", #cloud:boundaries()))
cloud:export(out .. "/torus_points.vtp")

local cyl = ps.shapes.cylinder{radius = 1, length = 3, n = 4000}
print(string.format("open cylinder: %d points, %d boundary loops", cyl:count(), #cyl:boundaries()))
cyl:export(out .. "/cylinder_points.vtp", {boundaries = true})

print(string.format("wrote %s/ in %.2f s", out, ps.clock() - t0))
