-- 201: global conformal parameterization of a torus of revolution (paper §3) at a
-- small size). The genus and the two homology loops are found from the points (fair Morse function), the
-- holomorphic 1-form is integrated to (θ1, θ2), and the modulus τ is read from its two periods:
-- exact τ = r/√(R² − r²) (0.577350 for R = 2, r = 1), conformal factor max/min (R + r)/(R − r) = 3.
--   pointshell scripts/201_torus_parameterization.lua [n] [robust|umbrella]
-- Image: 201_torus_checkerboard.png
local n = tonumber(ps.args[1]) or 6000
local laplacian = ps.args[2] or "robust"
local R, r = 2, 1
local exact = r / math.sqrt(R * R - r * r)

local c = ps.shapes.torus{R = R, r = r, n = n, seed = 1}
local t0 = ps.clock()
local p = ps.parameterize(c, {laplacian = laplacian})
local seconds = ps.clock() - t0
local info = p:info()
local tau = info.modulus
local err = tau[2] / exact - 1
local d = p:distortion()
local lo, hi = info.lambda[1], info.lambda[2]
local mean_lambda = 0
for i = 1, c:count() do mean_lambda = mean_lambda + p:conformal_factor(i) / c:count() end
print(string.format("torus R = %g, r = %g, %d points, %s Laplacian", R, r, n, laplacian))
print(string.format("genus %d, %d forms, %d zeros, %d patch, %d seams", info.genus, info.forms, info.zeros,
                    info.patches, info.seams))
print(string.format("tau = %.6f + %.6f i   exact %.6f i   error %+.3f %%", tau[1], tau[2], exact, 100 * err))
print(string.format("distortion sigma1/sigma2: mean %.4f  p95 %.4f  max %.4f", d.mean, d.p95, d.max))
print(string.format("conformal factor max/min %.4f (exact %.4f)", hi / lo, (R + r) / (R - r)))
print(string.format("conformal factor mean %.6f (theta is scaled to make it 1)", mean_lambda))
print(string.format("time %.2f s (1 core)", seconds))

assert(info.genus == 1 and info.forms == 2 and info.zeros == 0, "wrong topology")
assert(math.abs(mean_lambda - 1) < 1e-9, "the mean conformal factor is not 1")
-- Tolerances from the ladder in docs/param.md (robust: -0.16 % at 5000 points, -0.04 % at 20,000).
if laplacian == "robust" then
  assert(math.abs(err) < 0.005, "tau off by more than 0.5 %")
  assert(d.mean < 1.02, "mean distortion above 1.02")
  assert(math.abs(hi / lo / 3 - 1) < 0.05, "conformal factor ratio off by more than 5 %")
end
p:export("out/torus_param.vtp")
print("wrote out/torus_param.vtp")
ps.render(p, {file = "out/201_torus_checkerboard.png", width = 800, height = 600, color = "checkerboard"})
