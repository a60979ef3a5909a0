-- The run test_kill_resume kills: a vibrating plate writing a .pvd series (every frame) and a checkpoint every
-- 10 steps, to 160 steps; then its final state (final.vtp). With "resume" it continues from the checkpoint.
--   pointshell kill_run.lua DIR [resume]
local dir, resume = ps.args[1], ps.args[2] == "resume"
local steps, dt = 160, 2e-3
local s
if resume then
  s = ps.restore(dir .. "/run.ckpt")
else
  local c = ps.shapes.plate{width = 1, height = 1, n = 300, seed = 1}
  local p = ps.parameterize(c)
  s = ps.shell(p, {E = 1e6, thickness = 0.02, density = 1000, nodes = 30, basis = "quadratic", nonlinear = false})
  s:fix(c:select(function(x) return x < -0.49 end), "xyz")
  s:pressure(-1)
end
s:run{dt = dt, steps = steps - s:info().step, integrator = "newmark", series = dir .. "/run.pvd",
      checkpoint = {path = dir .. "/run.ckpt", every = 10}}
s:export(dir .. "/final.vtp")
