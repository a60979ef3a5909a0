-- Real-model sweep (a benchmark, not a ctest): the libcgal-demo models through the whole pipeline as a user
-- would drive it — ps.load, c:boundaries(), ps.parameterize with defaults, p:info(), p:distortion(), a shell of
-- 400 nodes with fixed points and a force (static steps, then dynamic steps), the checkerboard and domain
-- renders, p:export. Closed genus-0 models are also opened: one hole (a disk) and three holes (b = 3, like the
-- paper's Fig. 4 bunny). Every stage runs under pcall so one failure does not hide the next model; a crash or
-- hang shows as a missing row (run each model in its own process: docs/real-models.md).
--   pointshell bench/real_models.lua <meshes dir> <out dir> <model>[:<variant>] ...
--   variants: raw (default: the vertices as they are), hole1, hole3 (holes cut at extreme points), fig4 (the
--   paper's bunny opening, scripts/lib/fig4.lua);
--   a third field is the Laplacian's k (nefertiti::15: the error for 299 points asks for a smaller k)
-- Prints one markdown table row per model/variant (columns: docs/real-models.md) and a "detail" line per stage.
local dir, out = ps.args[1], ps.args[2]
assert(dir and out and ps.args[3], "usage: real_models.lua <meshes dir> <out dir> <model>[:variant] ...")

local function size_of(c)
  local b = c:bounds()
  return math.sqrt((b.max[1] - b.min[1]) ^ 2 + (b.max[2] - b.min[2]) ^ 2 + (b.max[3] - b.min[3]) ^ 2), b
end

local function dist(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end

-- The point of c farthest from q (and, with far, at least far from every point in far).
local function farthest(c, q)
  local best, bd = 1, -1
  for i = 1, c:count() do
    local d = dist(c:position(i), q)
    if d > bd then best, bd = i, d end
  end
  return best
end

-- Holes at extreme points: the first at the point farthest from the centre, the second farthest from it, the
-- third farthest from the nearer of those two, radius 0.04 of the diagonal (the bunny's ear-tip
-- radius, fig4.lua) and at least 5 point spacings.
local function open_holes(c, n)
  local size, b = size_of(c)
  local centre = {(b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2, (b.min[3] + b.max[3]) / 2}
  local p1 = c:position(farthest(c, centre))
  local p2 = c:position(farthest(c, p1))
  local best, bd = 1, -1
  for i = 1, c:count() do
    local q = c:position(i)
    local d = math.min(dist(q, p1), dist(q, p2))
    if d > bd then best, bd = i, d end
  end
  local p3 = c:position(best)
  local r = math.max(0.04 * size, 5 * c:spacing())  -- at least 5 spacings: a smaller hole is a sampling gap
  local o = c:cut_hole(p1, r)
  if n >= 3 then o = o:cut_hole(p2, r):cut_hole(p3, r) end
  return o
end

local function fmt(v, f) if v == nil then return "—" end return string.format(f or "%s", v) end

local function short(msg)
  msg = tostring(msg):gsub("\n.*", ""):gsub("|", "/")
  return msg
end

local function run(spec)
  local name, variant, k = spec:match("^([^:]+):?([^:]*):?(%d*)$")
  if variant == "" then variant = "raw" end
  local options = {}
  if k ~= "" then options.k = tonumber(k) end
  local tag = name .. (variant ~= "raw" and ("_" .. variant) or "") .. (k ~= "" and ("_k" .. k) or "")
  local row = {model = name, variant = variant .. (k ~= "" and (", k = " .. k) or "")}
  local c = ps.load(dir .. "/" .. name .. ".off")
  if variant == "hole1" then
    c = open_holes(c, 1)
  elseif variant == "hole3" then
    c = open_holes(c, 3)
  elseif variant == "fig4" then  -- the paper's bunny opening (ear tips and bottom), scripts/lib/fig4.lua
    c = dofile((arg[0]:match("^(.*)/") or ".") .. "/../scripts/lib/fig4.lua")(c)
  end
  row.points = c:count()
  local size = size_of(c)
  local ok, loops = pcall(function() return c:boundaries() end)
  row.loops = ok and #loops or ("error: " .. short(loops))

  local c0, t0 = os.clock(), ps.clock()
  local okp, p = pcall(ps.parameterize, c, options)
  row.cpu, row.wall = os.clock() - c0, ps.clock() - t0
  if not okp then
    row.param = short(p)
    return row
  end
  local info = p:info()
  row.genus, row.forms, row.zeros, row.patches, row.seams = info.genus, info.forms, info.zeros, info.patches, info.seams
  row.lambda = info.lambda
  local okd, d = pcall(function() return p:distortion() end)
  if okd then row.dmean, row.dp95, row.dmax = d.mean, d.p95, d.max else row.distortion = short(d) end

  -- Renders and export first: they need only the Param. Checker squares of 1/12 of the shorter θ extent (the
  -- default, 1/16 of the θ1 extent, is wider than a long thin model's θ2 extent: knot1 shows bands).
  local lo, hi = {math.huge, math.huge}, {-math.huge, -math.huge}
  for i = 1, c:count() do
    local t1, t2 = p:theta(i)
    lo[1], hi[1] = math.min(lo[1], t1), math.max(hi[1], t1)
    lo[2], hi[2] = math.min(lo[2], t2), math.max(hi[2], t2)
  end
  local checker = math.min(hi[1] - lo[1], hi[2] - lo[2]) / 12
  local okr, e = pcall(function()
    ps.render(p, {file = out .. "/" .. tag .. "_checker.png", color = "checkerboard", checker_size = checker,
                  width = 800, height = 600})
    ps.render(p, {file = out .. "/" .. tag .. "_domain.png", view = "domain", color = "checkerboard",
                  checker_size = checker, width = 800, height = 600})
    p:export(out .. "/" .. tag .. ".vtp")
  end)
  row.render = okr and "ok" or short(e)

  -- The shell: thickness 1 % of the size, fixed points (the longest rim, else a ball at one end), a force at
  -- the far end along the normal, F = D / size (a plate strip's tip would deflect about its size / 3; curved
  -- shells carry it in membrane action, far less).
  local oks, se = pcall(function()
    local h = 0.01 * size
    local E, nu = 1e7, 0.3
    local D = E * h ^ 3 / (12 * (1 - nu * nu))
    local s = ps.shell(p, {E = E, nu = nu, thickness = h, density = 1000, nodes = 400})
    local fixed, anchor
    if type(loops) == "table" and #loops > 0 then
      fixed = loops[1]
      anchor = c:position(loops[1][1])
    else
      anchor = c:position(1)
      fixed = c:select_sphere(anchor, 0.1 * size)
    end
    local tip = c:select_sphere(c:position(farthest(c, anchor)), 0.05 * size)
    s:fix(fixed, "xyz")
    local n = c:normal(farthest(c, anchor))
    local F = D / size
    s:force(tip, {F * n[1], F * n[2], F * n[3]})
    local st = s:solve_static{steps = 2}
    local far = farthest(c, anchor)
    local u = s:displacement(far)
    local r = s:run{dt = 1e-3, steps = 3}
    local si = s:info()
    return string.format("ok: %d nodes, static %d it, |u_tip| %.2g size, 3 steps %.2f s", si.nodes, st.iterations,
                         math.sqrt(u[1] ^ 2 + u[2] ^ 2 + u[3] ^ 2) / size, r.seconds)
  end)
  row.shell = oks and se or short(se)
  return row
end

for k = 3, #ps.args do
  local okr, row = pcall(run, ps.args[k])
  if not okr then
    print(string.format("| %s | driver error: %s |", ps.args[k], short(row)))
  else
    local dist_s = row.dmean and string.format("%.3f / %.3f", row.dmean, row.dp95) or fmt(row.distortion)
    print(string.format("| %s | %s | %d | %s | %s | %s | %s | %s | %s | %s | %.2f | %s | %s |", row.model, row.variant,
                        row.points, fmt(row.loops), fmt(row.genus), fmt(row.forms), fmt(row.zeros), fmt(row.patches),
                        fmt(row.seams), dist_s, row.cpu, row.param and ("error: " .. row.param) or fmt(row.render),
                        fmt(row.shell)))
  end
  io.stdout:flush()
end
