-- Benchmark (not a test): the paper's Table 1 for pointshell's runs of the same kinds of scene.
--   pointshell bench/table1.lua [data_dir]     data_dir: libcgal-demo's data (default build/test-data/data)
-- Columns as in the paper: example, figure, points, parameterization (s), nodes initial/final, simulation
-- (s/frame). Times are CPU seconds of this process (os.clock), one core. A row whose pipeline stops prints
-- the error instead of its figures.
local data = ps.args[1] or "build/test-data/data"
local here = (arg[0]:match("^(.*)/") or ".")

local function size_of(c)
  local b = c:bounds()
  return math.sqrt((b.max[1] - b.min[1]) ^ 2 + (b.max[2] - b.min[2]) ^ 2 + (b.max[3] - b.min[3]) ^ 2)
end

local function timed(f, ...)
  local t0 = os.clock()
  local a, b = f(...)
  return os.clock() - t0, a, b
end

-- Frames of a shell: CPU seconds per step over `steps` steps.
local function frames(s, dt, steps)
  local t0 = os.clock()
  s:run{dt = dt, steps = steps, integrator = "backward_euler"}
  return (os.clock() - t0) / steps
end

local function bunny_opened()
  local bunny = ps.load(data .. "/meshes/bunny00.off")
  return dofile(here .. "/../scripts/lib/fig4.lua")(bunny)
end

-- The rims of the opened bunny, lowest first (y is up).
local function rims_by_height(c)
  local loops = c:boundaries()
  local function mean_y(loop)
    local s = 0
    for _, i in ipairs(loop) do s = s + c:position(i)[2] end
    return s / #loop
  end
  table.sort(loops, function(a, b) return mean_y(a) < mean_y(b) end)
  return loops
end

local rows = {}
local function row(example, figure, f)
  local ok, r = pcall(f)
  if not ok then r = {error = tostring(r)} end
  r.example, r.figure = example, figure
  rows[#rows + 1] = r
  io.stderr:write(string.format("table1: %s done\n", example))
end

row("two-hole torus", "3", function()
  local c = ps.shapes.double_torus{R = 1, r = 0.3, n = 30000}
  local t = timed(ps.parameterize, c)
  return {points = c:count(), param = t}
end)

row("genus-1 model (knot1.off)", "5", function()
  local c = ps.load(data .. "/meshes/knot1.off")
  local t = timed(ps.parameterize, c)
  return {points = c:count(), param = t}
end)

-- The opened bunny, parameterized (timed), and a shell on it held at `held` and pulled at `pulled` (rims by
-- height: 1 the bottom, 2 and 3 the ears).
local function bunny_shell(options, held, pulled, force)
  local c = bunny_opened()
  local t, p = timed(ps.parameterize, c)
  local loops = rims_by_height(c)
  options.thickness = 0.01 * size_of(c)
  options.damping = {mass = 20, stiffness = 0}
  local function make()
    local s = ps.shell(p, options)
    s:fix(loops[held], "xyz")
    s:force(loops[pulled], force)
    return s
  end
  return c, t, make, loops
end

local function result(c, t, n0, s, frame)
  return {points = c:count(), param = t, nodes = n0 .. "/" .. s:info().nodes, frame = frame}
end

row("bunny (deform.)", "4 & 7", function()
  local c, t, make = bunny_shell({E = 5e7, nodes = 440, nonlinear = false}, 1, 3, {150, 0, 0})
  local s = make()
  local n0 = s:info().nodes
  return result(c, t, n0, s, frames(s, 0.01, 20))
end)

row("bunny bent by changing forces", "10", function()
  -- The user turns the force on the ears as they bend.
  local turning = function(time) return {100 * math.cos(4 * time), 0, 100 * math.sin(4 * time)} end
  local c, t, make, loops = bunny_shell({E = 1e7, nodes = 500}, 1, 3, turning)
  local s = make()
  s:force(loops[2], function(time) return {-100 * math.cos(4 * time), 0, 100 * math.sin(4 * time)} end)
  local n0 = s:info().nodes
  return result(c, t, n0, s, frames(s, 0.01, 20))
end)

row("bunny (fracture)", "4 & 11", function()
  -- The threshold: half the largest principal stress of the static solution (paper Fig. 11).
  local c, t, make = bunny_shell({E = 1e7, nodes = 440, nonlinear = false}, 2, 3, {0, 400, 0})
  local static = make()
  static:solve_static()
  local peak = 0
  for i = 1, c:count() do peak = math.max(peak, static:stress(i).max_principal or 0) end
  local s = make()
  s:fracture{threshold = 0.5 * peak}
  local n0 = s:info().nodes
  local t0 = os.clock()
  s:run{dt = 0.01, steps = 40, integrator = "backward_euler"}
  local f, cpu = s:fracture_frames(), 0
  for _, r in ipairs(f) do cpu = cpu + r.cpu_seconds end
  return result(c, t, n0, s, #f > 0 and cpu / #f or (os.clock() - t0) / 40)
end)

row("200k-point torus", "12 (size)", function()
  local c = ps.shapes.torus{R = 2, r = 1, n = 200000}
  local t, p = timed(ps.parameterize, c)
  local s = ps.shell(p, {E = 1e7, thickness = 0.02, nodes = 500, nonlinear = false})
  s:pressure(1)
  s:fix(c:select_box({-3.1, -3.1, -1.1}, {-2.5, 3.1, 1.1}), "xyz")
  local n0 = s:info().nodes
  return {points = c:count(), param = t, nodes = n0 .. "/" .. s:info().nodes, frame = frames(s, 0.01, 20)}
end)

print("| example | figure | points | parameterization (s) | nodes (initial/final) | simulation (s/frame) |")
print("| --- | --- | --- | --- | --- | --- |")
for _, r in ipairs(rows) do
  if r.error then
    print(string.format("| %s | %s | — | stops: %s | | |", r.example, r.figure, (r.error:gsub("\n", " "))))
  else
    print(string.format("| %s | %s | %d | %.2f | %s | %s |", r.example, r.figure, r.points, r.param,
                        r.nodes or "N/A", r.frame and string.format("%.3f", r.frame) or "N/A"))
  end
end
