-- Clouds on a rectangle that ps.shapes (blue noise) does not make, for scenarios and benchmarks:
--   local sample = dofile(<dir of this file> .. "/sampled_rectangle.lua")
--   local c = sample{kind = "jittered", n = 3000, aspect = 1, seed = 7, map = function(u, v) return x, y, z end}
-- kind: "jittered" (each interior grid point moved by up to ±30 % of the spacing per axis), "random" (i.i.d.
-- uniform interior points) or "noisy" (Gaussian noise of σ = 10 % of the spacing). The four sides keep exact
-- grid points (u or v exactly 0 or 1), so that conditions select real edge points. map(u, v), u, v ∈ [0, 1].
return function(o)
  local state = o.seed or 7
  local function uniform()
    state = (state * 1103515245 + 12345) % 2147483648
    return state / 2147483648
  end
  local function gauss()
    return math.sqrt(-2 * math.log(1 - uniform())) * math.cos(2 * math.pi * uniform())
  end
  local aspect = o.aspect or 1
  local nv = math.max(3, math.floor(math.sqrt(o.n / aspect) + 0.5))
  local nu = math.max(3, math.floor(nv * aspect + 0.5))
  local du, dv = 1 / (nu - 1), 1 / (nv - 1)
  local function clamp(x, lo, hi) return math.max(lo, math.min(hi, x)) end
  local pts = {}
  for i = 0, nu - 1 do
    for j = 0, nv - 1 do
      local u, v = i == nu - 1 and 1 or i * du, j == nv - 1 and 1 or j * dv
      if i > 0 and j > 0 and i < nu - 1 and j < nv - 1 then
        if o.kind == "jittered" then
          u, v = u + 0.6 * du * (uniform() - 0.5), v + 0.6 * dv * (uniform() - 0.5)
        elseif o.kind == "noisy" then
          u, v = u + 0.1 * du * gauss(), v + 0.1 * dv * gauss()
        elseif o.kind == "random" then
          u, v = uniform(), uniform()
        else
          error("sampled_rectangle: kind must be jittered, random or noisy, not " .. tostring(o.kind))
        end
        u, v = clamp(u, 0.25 * du, 1 - 0.25 * du), clamp(v, 0.25 * dv, 1 - 0.25 * dv)
      end
      pts[#pts + 1] = {o.map(u, v)}
    end
  end
  return ps.cloud(pts)
end
