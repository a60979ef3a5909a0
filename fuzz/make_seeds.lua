-- Writes the seeds of the binary-format harnesses: a parameterization cache of the plate fuzz_param_cache
-- knows, a checkpoint of a small shell on it, and one of a shell with a crack (fracture's section), and a
-- .vtp cloud. Run from the repository root: pointshell fuzz/make_seeds.lua OUTDIR, then fuzz/make_seeds.sh
-- strips the checkpoints' header and checksum (fuzz_checkpoint adds them back).
local out = ps.args[1] or "."
local c = ps.shapes.plate{width = 1, height = 1, n = 300, seed = 1}
local p = ps.parameterize(c)
p:save(out .. "/plate.psparam")

local small = ps.shapes.plate{width = 1, height = 1, n = 60, seed = 2}
small:save(out .. "/plate60.vtp")

local s = ps.shell(p, {nodes = 16, thickness = 0.01, nonlinear = false})
s:fix(c:select(function(x) return x < -0.49 end), "xyz")
s:force(c:select(function(x) return x > 0.49 end), {0, 0, -1})
s:step(1e-3)
s:checkpoint(out .. "/plate.ckpt")

local f = ps.shell(p, {nodes = 16, thickness = 0.01, nonlinear = false})
f:fix(c:select(function(x) return x < -0.49 end), "xyz")
f:fracture{threshold = 1e12, cracks = {{patch = 1, points = {{0.4, 0.5}, {0.6, 0.5}}}}}
f:step(1e-3)
f:checkpoint(out .. "/cracked.ckpt")
