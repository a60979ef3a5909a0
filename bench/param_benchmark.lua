-- Parameterization benchmark: the torus modulus ladder for both Laplacians
-- (points vs error vs time), the opened bunny, and a 200,000-point torus with the process's peak memory.
--   pointshell bench/param_benchmark.lua [bunny00.off] [ladder|bunny|big|all]
-- Single-threaded (the stages run on one core). Prints the call's wall and process CPU time (CPU is the comparable
-- figure on the shared machine; the per-stage split is wall clock) and, for "big", the peak memory (VmHWM).
local path = ps.args[1] or ((os.getenv("POINTSHELL_TEST_DATA") or "build/test-data") .. "/data/meshes/bunny00.off")
local what = ps.args[2] or "all"

local function peak_mib()
  local f = io.open("/proc/self/status")
  if not f then return 0 end
  for line in f:lines() do
    local kb = line:match("^VmHWM:%s+(%d+)")
    if kb then f:close() return tonumber(kb) / 1024 end
  end
  f:close()
  return 0
end

local exact = 1 / math.sqrt(3)
if what == "ladder" or what == "all" then
  print("torus R = 2, r = 1: modulus tau (exact 0.577350 i)")
  print(string.format("%-9s %8s %10s %9s %8s %8s %8s %8s", "laplacian", "points", "Im tau", "error %", "QC mean", "lam ratio", "wall s", "cpu s"))
  for _, lap in ipairs{"robust", "umbrella"} do
    for _, n in ipairs{5000, 10000, 20000, 40000} do
      local c = ps.shapes.torus{R = 2, r = 1, n = n}
      local t0, c0 = ps.clock(), os.clock()
      local p = ps.parameterize(c, {laplacian = lap, k = lap == "robust" and 30 or 12})
      local s, cpu = ps.clock() - t0, os.clock() - c0
      local i = p:info()
      print(string.format("%-9s %8d %10.6f %+9.3f %8.4f %8.4f %8.2f %8.2f", lap, n, i.modulus[2], 100 * (i.modulus[2] / exact - 1),
                          p:distortion().mean, i.lambda[2] / i.lambda[1], s, cpu))
    end
  end
end

if what == "bunny" or what == "all" then
  local bunny = ps.load(path)
  local opened = dofile((arg[0]:match("^(.*)/") or ".") .. "/../scripts/lib/fig4.lua")(bunny)
  opened:normal(1)
  local nb = #opened:boundaries()
  local t0, c0 = ps.clock(), os.clock()
  local p = ps.parameterize(opened)
  local s, cpu = ps.clock() - t0, os.clock() - c0
  local i = p:info()
  local d = p:distortion()
  print(string.format("bunny opened (Fig. 4): %d points, %d boundaries, %d forms, %d zeros; QC mean %.3f p95 %.3f; " ..
                      "parameterize %.2f s wall, %.2f s cpu (paper 99.85 s for 50,002 points: ratio %.0fx)", opened:count(), nb,
                      i.forms, i.zeros, d.mean, d.p95, s, cpu, 99.85 / cpu))
  for name, t in pairs(i.stages) do print(string.format("  %-32s %.3f s", name, t)) end
  p:export("out/bunny_param.vtp")
end

if what == "big" or what == "all" then
  local c = ps.shapes.torus{R = 2, r = 1, n = 200000}
  c:normal(1)
  local t0, c0 = ps.clock(), os.clock()
  local p = ps.parameterize(c)
  local s, cpu = ps.clock() - t0, os.clock() - c0
  local i = p:info()
  print(string.format("torus 200,000 points: tau %.6f (error %+.3f %%), QC mean %.4f, parameterize %.2f s " ..
                      "wall, %.2f s cpu (paper 866 s for 200,219 points: ratio %.0fx), peak memory of the process %.0f MiB",
                      i.modulus[2], 100 * (i.modulus[2] / exact - 1), p:distortion().mean, s, cpu, 866.45 / cpu, peak_mib()))
  for name, t in pairs(i.stages) do print(string.format("  %-32s %.3f s", name, t)) end
end
