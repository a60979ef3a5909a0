-- Benchmark (not a test): time of each point-cloud stage on the bunny and on a 200,000-point torus.
--   build/app/pointshell bench/pointcloud_timings.lua build/test-data/data/meshes/bunny00.off
-- Prints wall-clock and process CPU seconds: on a shared machine the CPU figure is the comparable one.
local function timed(label, f)
  local t0, c0 = ps.clock(), os.clock()
  local r = f()
  print(string.format("  %-34s %8.3f s wall %8.3f s cpu", label, ps.clock() - t0, os.clock() - c0))
  return r
end

local function run(name, make)
  print(name)
  local c = timed("load / generate", make)
  print(string.format("  %-34s %8d", "points", c:count()))
  timed("spacing (kd-tree + 1-NN)", function() return c:spacing() end)
  timed("normals (jet, k = 16)", function() return c:estimate_normals{k = 16, method = "jet"} end)
  timed("normals (pca, k = 16)", function() return c:estimate_normals{k = 16, method = "pca"} end)
  local loops = timed("boundaries (k = 24)", function() return c:boundaries() end)
  print(string.format("  %-34s %8d", "boundary loops", #loops))
  timed("save .ply", function() c:save("bench-out/" .. name .. ".ply") end)
  timed("export .vtp", function() c:export("bench-out/" .. name .. ".vtp") end)
end

local bunny = ps.args[1]
if bunny then run("bunny00", function() return ps.load(bunny) end) end
run("torus200k", function() return ps.shapes.torus{n = 200000} end)
