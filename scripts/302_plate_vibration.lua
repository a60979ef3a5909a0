-- 302: free vibration of a simply supported plate: natural frequencies against the exact π²(m² + n²), then
-- an undamped Newmark run (energy conserved) with the time per frame of a linear model (factored once).
-- Run:  pointshell scripts/302_plate_vibration.lua
-- Image: 302_plate_displacement.png
local a, t, E, nu, rho = 1.0, 0.01, 1e7, 0.3, 1000
local D = E * t ^ 3 / (12 * (1 - nu ^ 2))
local c = ps.shapes.plate{width = a, height = a, n = 2000, seed = 5}
local p = ps.parameterize(c)
local s = ps.shell(p, {E = E, nu = nu, thickness = t, density = rho, nodes = 500, basis = "cubic",
                       quadrature = 4, nonlinear = false})
local edge = c:select(function(x, y) return math.abs(math.abs(x) - a / 2) < 1e-9 or math.abs(math.abs(y) - a / 2) < 1e-9 end)
s:fix(edge, "xyz")

local f = s:modes(6)
local exact = {19.739, 49.348, 49.348, 78.957, 98.696, 98.696}
for k = 1, 6 do
  local lam = 2 * math.pi * f[k] * a ^ 2 * math.sqrt(rho * t / D)
  print(string.format("mode %d: lambda %.3f exact %.3f error %.2f %%", k, lam, exact[k], 100 * (lam / exact[k] - 1)))
  assert(math.abs(lam / exact[k] - 1) < 0.01, "frequency off by more than 1 %")
end

-- A short pressure pulse, then free vibration.
s:pressure(function(time) return time < 0.0475 and -5.0 or 0.0 end)   -- ends mid-step
local dt = 0.005
s:run{dt = dt, steps = 10, integrator = "newmark"}
local e0 = s:energy()
local E0 = e0.kinetic + e0.membrane + e0.bending
local r = s:run{dt = dt, steps = 100, integrator = "newmark"}
local e1 = s:energy()
local E1 = e1.kinetic + e1.membrane + e1.bending
print(string.format("Newmark: energy %.6g -> %.6g (relative change %.2e); %d nodes, %.3f ms/frame, %d factorizations",
                    E0, E1, math.abs(E1 / E0 - 1), s:info().nodes, 1e3 * r.seconds / r.steps, r.factorizations))
assert(math.abs(E1 / E0 - 1) < 1e-3, "Newmark energy drift")
assert(r.factorizations == 0, "a linear model with a fixed dt factors once")
ps.render(s, {file = "out/302_plate_displacement.png", color = "displacement", width = 800, height = 600,
              title = "Free vibration: displacement after 110 Newmark steps"})
