-- 110: off-screen images of point clouds (no display needed).
--   pointshell scripts/110_render_cloud.lua            writes out/110_*.png
-- A sphere coloured by height with its colour bar, a torus from a chosen camera, and a log-log chart.
-- The GL context is created by the first image and reused (stage counter "gl_context").
-- Image: 110_sphere_height.png
-- Image: 110_torus_x.png
-- Image: 110_plot.png

-- 1. Nothing rendered yet: no GL context.
local sphere = ps.shapes.sphere{radius = 1, n = 20000}
assert(ps.stage_count("gl_context") == 0)

-- 2. The sphere coloured by height (z), with a title and units on the scalar bar.
local info = ps.render(sphere, {file = "out/110_sphere_height.png", width = 800, height = 600,
                                color = "z", units = "m", title = "Sphere, coloured by height"})
print(string.format("sphere: %d points, z in [%.3f, %.3f], %.2f s", info.points, info.min, info.max, info.seconds))
assert(info.field == "z" and math.abs(info.max - 1) < 0.01 and math.abs(info.min + 1) < 0.01)

-- 3. A torus seen from above and to the side, coloured by x.
local torus = ps.shapes.torus{R = 2, r = 1, n = 30000}
info = ps.render(torus, {file = "out/110_torus_x.png", width = 800, height = 600, color = "x",
                         camera = {position = {0, -11, 9}, focal = {0, 0, 0}, up = {0, 0, 1}},
                         title = "Torus, coloured by x"})
assert(math.abs(info.max - 3) < 0.01)

-- 4. A chart: error against time on log-log axes (synthetic data: two orders of convergence).
local t, e1, e2 = {}, {}, {}
for k = 1, 6 do
  t[k] = 0.01 * 2 ^ k
  e1[k] = 0.5 / 2 ^ k
  e2[k] = 0.5 / 4 ^ k
end
ps.plot{file = "out/110_plot.png", title = "Error against run time", x_label = "time [s]", y_label = "error",
        log_x = true, log_y = true, series = {{name = "order 1", x = t, y = e1}, {name = "order 2", x = t, y = e2}}}

-- 5. One context for all three images.
assert(ps.stage_count("gl_context") == 1, "the GL context was created more than once")
for _, f in ipairs{"out/110_sphere_height.png", "out/110_torus_x.png", "out/110_plot.png"} do
  assert(io.open(f, "rb"), "missing " .. f):close()
end
print("110_render_cloud: ok")
