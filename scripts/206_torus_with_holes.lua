-- 206: genus >= 1 with boundaries from Lua: a torus with one hole and with two holes. The genus is
-- found (not given), 2g + b - 1 forms, the zeros of the chosen handle form lie on the rims (with one
-- boundary every closed form has flux 0 through it, so its normal derivative changes sign along the rim),
-- and the paper's patch decomposition: one cylinder whose top and bottom sides are partly the rims (free)
-- and partly glued to each other across the level curves that leave the rims at their zeros (docs/param.md
-- "Genus >= 1 with boundaries"). The domain view shows the rectangle, its seams and the rim zeros.
--   pointshell scripts/206_torus_with_holes.lua
-- Image: torus_2_holes_domain.png
for holes = 1, 2 do
  local c = ps.shapes.torus{R = 2, r = 1, n = 6000}:cut_hole({3, 0, 0}, 0.5)
  if holes == 2 then c = c:cut_hole({-3, 0, 0}, 0.5) end
  local p = ps.parameterize(c)
  local info = p:info()
  local d = p:distortion()
  print(string.format("torus with %d hole(s): %d points, genus %d, %d boundaries, %d forms, %d zeros, %d patches, " ..
    "%d seams, distortion mean %.4f p95 %.4f, %.2f s", holes, c:count(), info.genus, info.boundaries, info.forms,
    info.zeros, info.patches, info.seams, d.mean, d.p95, info.seconds))
  assert(info.genus == 1 and info.boundaries == holes and info.forms == 1 + holes, "wrong topology")
  -- Rim zeros: 2 per rim for the handle forms of these tori (2g - 2 + b = b with rim zeros counting one half).
  assert(info.zeros == 2 * holes, "expected " .. 2 * holes .. " zeros on the rims, got " .. info.zeros)
  assert(info.patches == 1 and info.seams >= 2, "no patch decomposition")
  -- Measured 1.0074 (one hole) and 1.0246 (two holes) at 6,000 points (docs/param.md).
  assert(d.mean < 1.05, "distortion too large: " .. d.mean)
  local file = string.format("out/torus_%d_holes_domain.png", holes)
  ps.render(p, {file = file, view = "domain", color = "checkerboard", width = 640, height = 480})
  local h = assert(io.open(file, "rb"), file .. " was not written")
  assert(h:read(8) == "\137PNG\r\n\26\n", file .. " is not a PNG")
  h:close()
  print("wrote " .. file)
end
