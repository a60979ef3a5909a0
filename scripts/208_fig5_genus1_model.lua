-- 208: the paper's Fig. 5 — the global conformal parameterization of a genus-1 real model: the vertices of
-- libcgal-demo's knot1.off (a trefoil tube, 3,200 points, no faces read). The genus and the two homology loops
-- are found from the points; the holomorphic 1-form has no zero, so the whole model maps to one
-- parallelogram with two seams.
--   pointshell scripts/208_fig5_genus1_model.lua [model.off]
-- Image: 208_knot_checkerboard.png
-- Image: 208_knot_domain.png
local path = ps.args[1]
if not path then
  local data = os.getenv("POINTSHELL_TEST_DATA")
  path = data and (data .. "/data/meshes/knot1.off")
end
if not path then
  print("208: give a genus-1 model (the tests pass libcgal-demo's knot1.off)")
  return
end
local c = ps.load(path)
local p = ps.parameterize(c)
local info, d = p:info(), p:distortion()
print(string.format("%s: %d points, genus %d, %d forms, %d zeros, distortion mean %.4f p95 %.4f, %.2f s", path,
                    c:count(), info.genus, info.forms, info.zeros, d.mean, d.p95, info.seconds))
assert(info.genus == 1 and info.boundaries == 0 and info.forms == 2 and info.zeros == 0, "wrong topology")
assert(info.modulus and info.modulus[2] > 0, "a torus has a modulus with Im τ > 0")
-- Measured 1.0237 for knot1.off (docs/topology.md).
if path:match("knot1%.off$") then
  assert(d.mean < 1.04, string.format("distortion mean %.4f above 1.04", d.mean))
end
-- Squares a quarter of the short period (around the tube) on a side.
local short = math.huge
for _, q in ipairs(p:periods()) do short = math.min(short, math.sqrt(q[1] ^ 2 + q[2] ^ 2)) end
local r = ps.render(p, {file = "out/208_knot_checkerboard.png", color = "checkerboard", checker_size = short / 4,
                        width = 900, height = 700, title = "Fig. 5: a genus-1 model, checkerboard of (theta1, theta2)"})
assert(math.abs(r.checker_size - short / 4) < 1e-12 * short, "checker size not applied")
ps.render(p, {file = "out/208_knot_domain.png", view = "domain", color = "lambda", width = 900, height = 500,
              title = string.format("Fig. 5: the fundamental parallelogram, τ = %.3f + %.3fi", info.modulus[1],
                                    info.modulus[2])})
