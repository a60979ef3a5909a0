-- Families of clouds the pipeline was not tuned on, each with its known topology, shared by the robustness
-- tests (tests/robustness/, small sizes) and the benchmark (bench/robustness.lua, full size):
--   local R = dofile(<dir of this file> .. "/robustness_families.lua")
--   local c, truth = R.families.torus_noise25.make(seed, "small", meshes_dir)
--   local result = R.check(c, truth)   -- {ok = bool, loops = n, genus = g | nil, message = "..."}
-- A case passes when c:boundaries() finds the true number of loops and ps.parameterize (all defaults) makes
-- a map whose genus and boundary count are the true ones.
local R = {}

-- Point counts per size: "small" keeps a test case near a second, "full" is the size users work at.
local sizes = {
  torus = {small = 4000, full = 20000},
  double_torus = {small = 8000, full = 30000},
  sphere = {small = 4000, full = 20000},
}

local function count(kind, size)
  local n = sizes[kind][size]
  assert(n, "size must be 'small' or 'full' (got " .. tostring(size) .. ")")
  return n
end

-- A closed surface from ps.shapes, i.i.d. random points (or blue noise, the generators' default, as the
-- reference) with optional noise (in spacings) and grading.
local function closed(kind, genus, options)
  return function(seed, size)
    local o = {n = count(kind, size), seed = seed, sampling = options.sampling or "random"}
    for k, v in pairs(options) do o[k] = v end
    return ps.shapes[kind](o), {genus = genus, loops = 0}
  end
end

local function dist(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end

-- The seeded random numbers of one case (Lua's generator, reseeded per case: reproducible per seed).
local function rng(seed, salt)
  math.randomseed(seed * 7919 + salt)
  return function(a, b) return a + (b - a) * math.random() end
end

-- Unit sphere, 3 holes of random radii in [2, 10] spacings at random centres at least 3 spacings apart.
local function sphere_holes(seed, size)
  local c = ps.shapes.sphere{n = count("sphere", size), seed = seed}
  local h = c:spacing()
  local u = rng(seed, 1)
  local holes = {}
  while #holes < 3 do
    local z, a = u(-1, 1), u(0, 2 * math.pi)
    local s = math.sqrt(1 - z * z)
    local p, r = {s * math.cos(a), s * math.sin(a), z}, u(2, 10) * h
    local apart = true
    for _, q in ipairs(holes) do
      if dist(p, q.centre) < r + q.radius + 3 * h then apart = false end
    end
    if apart then holes[#holes + 1] = {centre = p, radius = r} end
  end
  local detail = {}
  for _, q in ipairs(holes) do
    c = c:cut_hole(q.centre, q.radius)
    detail[#detail + 1] = string.format("r %.2f h at (%.3f, %.3f, %.3f)", q.radius / h, q.centre[1], q.centre[2], q.centre[3])
  end
  return c, {genus = 0, loops = 3, detail = "holes " .. table.concat(detail, ", ")}
end

-- bunny00.off opened at the two ear tips and the bottom (the centres of scripts/lib/fig4.lua), each centre
-- moved to the point nearest a random offset of up to 3 spacings, each radius random in [1.5, 10] spacings.
local function bunny_opened(seed, size, meshes)
  assert(meshes, "the bunny family needs the libcgal-demo meshes directory")
  local c = ps.load(meshes .. "/bunny00.off")
  if size == "small" then c = c:resample{spacing = 2 * c:spacing()} end
  local b = c:bounds()
  local diag = dist(b.min, b.max)
  local function highest(away)
    local best, by = nil, -math.huge
    for i = 1, c:count() do
      local p = c:position(i)
      if (not away or dist(p, away) > 0.2 * diag) and p[2] > by then best, by = p, p[2] end
    end
    return best
  end
  local ear1 = highest(nil)
  local ear2 = highest(ear1)
  local bottom = c:position(c:nearest{(b.min[1] + b.max[1]) / 2, b.min[2], (b.min[3] + b.max[3]) / 2})
  local h = c:spacing()
  local u = rng(seed, 2)
  local o, detail = c, {}
  for _, centre in ipairs({ear1, ear2, bottom}) do
    local q = {centre[1] + u(-3, 3) * h, centre[2] + u(-3, 3) * h, centre[3] + u(-3, 3) * h}
    local at, r = o:position(o:nearest(q)), u(1.5, 10) * h
    o = o:cut_hole(at, r)
    detail[#detail + 1] = string.format("r %.2f h at (%.4f, %.4f, %.4f)", r / h, at[1], at[2], at[3])
  end
  return o, {genus = 0, loops = 3, detail = string.format("h = %.4g, holes ", h) .. table.concat(detail, ", ")}
end

-- Families in report order (the blue-noise ones are the reference the others are compared with).
R.order = {"torus_blue_noise", "double_torus_blue_noise", "torus_random", "torus_noise10", "torus_noise25", "torus_noise50", "torus_graded",
           "double_torus_random", "double_torus_noise10", "double_torus_noise25", "double_torus_noise50",
           "double_torus_graded", "sphere_3holes", "bunny_opened"}

R.families = {
  torus_blue_noise = {make = closed("torus", 1, {sampling = "blue_noise"}), what = "torus, blue noise (reference)"},
  double_torus_blue_noise = {make = closed("double_torus", 2, {sampling = "blue_noise"}),
                             what = "double torus, blue noise (reference)"},
  torus_random = {make = closed("torus", 1, {}), what = "torus, i.i.d. random"},
  torus_noise10 = {make = closed("torus", 1, {noise = 0.10}), what = "torus, random, noise 10 %"},
  torus_noise25 = {make = closed("torus", 1, {noise = 0.25}), what = "torus, random, noise 25 %"},
  torus_noise50 = {make = closed("torus", 1, {noise = 0.50}), what = "torus, random, noise 50 %"},
  torus_graded = {make = closed("torus", 1, {grading = 4}), what = "torus, random, graded 4:1"},
  double_torus_random = {make = closed("double_torus", 2, {}), what = "double torus, i.i.d. random"},
  double_torus_noise10 = {make = closed("double_torus", 2, {noise = 0.10}), what = "double torus, random, noise 10 %"},
  double_torus_noise25 = {make = closed("double_torus", 2, {noise = 0.25}), what = "double torus, random, noise 25 %"},
  double_torus_noise50 = {make = closed("double_torus", 2, {noise = 0.50}), what = "double torus, random, noise 50 %"},
  double_torus_graded = {make = closed("double_torus", 2, {grading = 4}), what = "double torus, random, graded 4:1"},
  sphere_3holes = {make = sphere_holes, what = "sphere, 3 holes of 2-10 spacings"},
  bunny_opened = {make = bunny_opened, what = "bunny00 opened at 3 jittered centres, 1.5-10 spacings"},
}

local function short(msg) return (tostring(msg):gsub("\n.*", "")) end

-- Runs the pipeline's topology on c and compares with the truth.
function R.check(c, truth)
  local res = {}
  local ok, loops = pcall(function() return c:boundaries() end)
  if not ok then
    res.message = "boundaries: " .. short(loops)
    return res
  end
  res.loops = #loops
  local okp, p = pcall(ps.parameterize, c)
  if not okp then
    res.message = short(p)
    return res
  end
  local info = p:info()
  res.genus = info.genus
  if res.loops ~= truth.loops or info.boundaries ~= truth.loops or info.genus ~= truth.genus then
    res.message = string.format("map with genus %d and %d boundaries (cloud: %d loops); the truth is genus %d, %d loops",
                                info.genus, info.boundaries, res.loops, truth.genus, truth.loops)
    res.silent = true
    return res
  end
  res.ok = true
  return res
end

return R
