-- 205: a closed genus-2 surface (ps.shapes.double_torus): the genus is found
-- (4 saddles of the fair Morse function), 4 basis forms, 2 zeros, and the paper's patch decomposition:
-- cylinders between the critical levels through the zeros, each sliced to a rectangle, with the seam table.
--   pointshell scripts/205_double_torus_patches.lua
-- Image: 205_double_torus_checkerboard.png
-- Image: 205_double_torus_domain.png
local c = ps.shapes.double_torus{R = 1, r = 0.3, n = 8000}
local p = ps.parameterize(c)
local info = p:info()
local d = p:distortion()
print(string.format("double torus: %d points, genus %d, %d forms, %d zeros, %d patches, %d seams, distortion mean %.4f, %.2f s",
  c:count(), info.genus, info.forms, info.zeros, info.patches, info.seams, d.mean, info.seconds))
assert(info.genus == 2 and info.forms == 4 and info.zeros == 2, "wrong topology")
assert(info.patches >= 2 and info.seams >= 2 * info.patches, "no patch decomposition")
-- Measured 1.0052 at 8,000 points (docs/BENCHMARKS.md, Topology).
assert(d.mean < 1.02, "distortion too large: " .. d.mean)
p:export("out/double_torus_param.vtp")
print("wrote out/double_torus_param.vtp (theta, patch, lambda, omega1, omega2)")
ps.render(p, {file = "out/205_double_torus_checkerboard.png", width = 800, height = 600, color = "checkerboard"})
ps.render(p, {file = "out/205_double_torus_domain.png", view = "domain", color = "patch", width = 800, height = 600})
