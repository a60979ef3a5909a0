-- 301: a simply supported square plate under uniform pressure (docs/shell.md).
-- The plate is parameterized by the real pipeline (ps.parameterize: a disk mapped to a rectangle), turned
-- into a meshless Kirchhoff–Love shell, supported along its boundary and loaded by a pressure.
-- Run:  pointshell scripts/301_plate_static.lua
-- Image: plate_stress.png
-- Image: plate_domain.png
local a, t, E, nu, q = 1.0, 0.01, 1e7, 0.3, 1.0
local D = E * t ^ 3 / (12 * (1 - nu ^ 2))

local c = ps.shapes.plate{width = a, height = a, n = 2500, seed = 3}
local p = ps.parameterize(c)
local s = ps.shell(p, {E = E, nu = nu, thickness = t, nodes = 400, basis = "cubic", quadrature = 5,
                       nonlinear = false})

-- The boundary: points on the four edges.
local edge = c:select(function(x, y, z) return math.abs(math.abs(x) - a / 2) < 1e-9 or math.abs(math.abs(y) - a / 2) < 1e-9 end)
s:fix(edge, "xyz")
s:pressure(-q)                              -- along the normal (+z): downwards
local r = s:solve_static{}

local centre = c:nearest({0, 0, 0})
local w = -s:displacement(centre)[3]
local ref = 0.00406235 * q * a ^ 4 / D
local info = s:info()
print(string.format("SS plate: nodes %d, w_centre %.6g, reference %.6g, error %.3f %%, %.2f s",
                    info.nodes, w, ref, 100 * (w / ref - 1), r.seconds))
local M = -s:stress(centre).bending[1]
print(string.format("centre moment %.5g, reference %.5g, error %.2f %%", M, 0.0478864 * q * a ^ 2,
                    100 * (M / (0.0478864 * q * a ^ 2) - 1)))
assert(math.abs(w / ref - 1) < 0.01, "deflection off by more than 1 %")
local e = s:energy()
-- Clapeyron: the strain energy is half the work of the load at equilibrium.
assert(math.abs(e.membrane + e.bending - 0.5 * e.external) < 1e-6 * e.external, "energy balance")
s:export("plate.vtp")
-- The deformed plate coloured by the largest principal face stress, and the parameter domain with the nodes.
ps.render(s, {file = "plate_stress.png", width = 800, height = 600, title = "SS plate: max principal stress"})
ps.render(s, {file = "plate_domain.png", view = "domain", width = 600, height = 600})
