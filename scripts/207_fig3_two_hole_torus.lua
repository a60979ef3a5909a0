-- 207: the paper's Fig. 3 — the two-hole torus's global conformal parameterization: isolines of θ1 and of
-- θ2 on the surface, the patches (cylinders between the critical levels through the 2 zeros, each sliced
-- into a rectangle), the checkerboard of (θ1, θ2) and the parameter domain. The paper's model has 29,998
-- points; the test runs 8,000.
--   pointshell scripts/207_fig3_two_hole_torus.lua [n]
-- Image: 207_theta1.png
-- Image: 207_theta2.png
-- Image: 207_patches.png
-- Image: 207_checkerboard.png
-- Image: 207_domain.png
local n = tonumber(ps.args[1]) or 8000
local c = ps.shapes.double_torus{R = 1, r = 0.3, n = n}
local t0 = ps.clock()
local p = ps.parameterize(c)
local info, d = p:info(), p:distortion()
print(string.format("two-hole torus: %d points, genus %d, %d forms, %d zeros, %d patches, %d seams, "
                    .. "distortion mean %.4f, %.2f s", c:count(), info.genus, info.forms, info.zeros, info.patches,
                    info.seams, d.mean, ps.clock() - t0))
assert(info.genus == 2 and info.forms == 4 and info.zeros == 2, "wrong topology")
assert(info.patches >= 3, "the decomposition has a cylinder per handle and one around both")
-- Measured 1.0052 at 8,000 points and 1.0046 at 10,000 (docs/topology.md).
assert(d.mean < 1.012, string.format("distortion mean %.4f above 1.012", d.mean))

local camera = {position = {0, -4.2, 3.2}, focal = {0, 0, 0}, up = {0, 0, 1}}
for _, field in ipairs{"theta1", "theta2"} do
  local r = ps.render(p, {file = "out/207_" .. field .. ".png", color = field, isolines = 24, camera = camera,
                          width = 900, height = 600, title = "Fig. 3: isolines of " .. field})
  assert(r.field == field and r.max > r.min, field .. ": nothing drawn")
end
ps.render(p, {file = "out/207_patches.png", color = "patch", camera = camera, width = 900, height = 600,
              colorbar = false, title = string.format("Fig. 3: %d patches", info.patches)})
ps.render(p, {file = "out/207_checkerboard.png", color = "checkerboard", camera = camera, width = 900, height = 600})
ps.render(p, {file = "out/207_domain.png", view = "domain", color = "patch", width = 900, height = 600,
              colorbar = false, title = "Fig. 3: the rectangles, their seams and the zeros (red)"})
