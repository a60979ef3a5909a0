-- Makes the README's gallery (docs/gallery/*.png) with the project's own pipeline:
--   build/app/pointshell docs/gallery/make_gallery.lua build/test-data/data/meshes/bunny00.off docs/gallery
local bunny_path = assert(ps.args[1], "usage: make_gallery.lua bunny00.off OUTDIR")
local out = ps.args[2] or "gallery"

-- 1. The bunny opened at the two ear tips and the bottom (paper Fig. 4), parameterized, checkerboard.
local bunny = ps.load(bunny_path)
local opened = dofile((arg[0]:match("^(.*)/") or ".") .. "/../../scripts/lib/fig4.lua")(bunny)
local p = ps.parameterize(opened)
local info = p:info()
-- bunny00.off is y-up: look at its face from the front-left, slightly above.
local b = opened:bounds()
local c = {(b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2, (b.min[3] + b.max[3]) / 2}
local size = b.max[2] - b.min[2]
local camera = {position = {c[1] - 1.2 * size, c[2] + 0.9 * size, c[3] + 3.2 * size}, focal = c, up = {0, 1, 0}}
print(string.format("bunny: genus %d, %d boundaries, %d forms, %.2f s", info.genus, info.boundaries, info.forms, info.seconds))
ps.render(p, {file = out .. "/bunny_checkerboard.png", width = 900, height = 700, color = "checkerboard", camera = camera,
              title = "bunny opened at the ears and the bottom: global conformal parameterization"})
ps.render(p, {file = out .. "/bunny_domain.png", width = 900, height = 700, view = "domain", color = "lambda",
              title = "bunny: parameter domain coloured by the conformal factor"})

-- 2. A torus: the checkerboard of its conformal parameterization.
local torus = ps.parameterize(ps.shapes.torus{n = 20000})
ps.render(torus, {file = out .. "/torus_checkerboard.png", width = 900, height = 700, color = "checkerboard",
                  title = "torus: conformal checkerboard"})

-- 3. A closed genus-2 surface: the paper's patch decomposition (cylinders sliced into rectangles, glued by
--    the seam table), on the surface and in the parameter plane.
local dt = ps.parameterize(ps.shapes.double_torus{n = 12000})
ps.render(dt, {file = out .. "/double_torus_checkerboard.png", width = 900, height = 700, color = "checkerboard",
               title = "double torus (genus 2): conformal checkerboard"})
ps.render(dt, {file = out .. "/double_torus_domain.png", width = 900, height = 700, view = "domain", color = "patch",
               title = "double torus: patches, seams and the 2 zeros"})

-- 4. Genus >= 1 with boundaries: a torus with two holes (genus found: 1; 2g + b - 1 = 3 forms; the chosen
--    form's 4 zeros sit on the rims, so the rectangle's sides are partly rims, partly glued).
local holed = ps.shapes.torus{n = 12000}:cut_hole({3, 0, 0}, 0.5):cut_hole({-3, 0, 0}, 0.5)
local th = ps.parameterize(holed)
ps.render(th, {file = out .. "/torus_holes_checkerboard.png", width = 900, height = 700, color = "checkerboard",
               title = "torus with two holes: conformal checkerboard"})
ps.render(th, {file = out .. "/torus_holes_domain.png", width = 900, height = 700, view = "domain", color = "lambda",
               title = "torus with two holes: domain, seams and the rim zeros"})

-- 5. A shell, when the shell stage is built: a clamped plate under a corner load, coloured by stress.
if ps.shell then
  local c = ps.shapes.plate{width = 1, height = 1, n = 3000}
  local s = ps.shell(ps.parameterize(c), {E = 1e7, nu = 0.3, thickness = 0.01, nodes = 300})
  s:clamp(c:select(function(x) return x < -0.5 + 1e-9 end))
  s:force(c:select_sphere({0.5, 0.5, 0}, 0.05), {0, 0, -0.5})
  s:solve_static{}
  ps.render(s, {file = out .. "/plate_stress.png", width = 900, height = 700, color = "max_principal_stress",
                title = "clamped plate under a corner load: max principal stress"})
  ps.render(s, {file = out .. "/plate_domain.png", width = 900, height = 700, view = "domain",
                title = "plate: parameter domain with simulation nodes"})
end
print("wrote " .. out)
