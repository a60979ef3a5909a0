-- The built-in default scenario: `pointshell` with no script runs this.
-- A generated shape, no downloads; every result goes to ./pointshell-out/:
--   plate_points.vtp        the point cloud, with its boundary loop marked
--   plate_param.vtp         its conformal parameterization (theta, patch, lambda)
--   plate_run.pvd + frames  a cantilevered plate under a force schedule, one frame per step (ParaView)
--   plate_stress.png        the deformed plate coloured by the max principal stress
--   plate_domain.png        the parameter domain with the simulation nodes
--   plate_checkerboard.png  the parameterization's checkerboard
local out = "pointshell-out"
local t0 = ps.clock()

-- 1. Points: a 1 m × 0.5 m plate sampled with 3,000 blue-noise points (edges sampled exactly).
local cloud = ps.shapes.plate{width = 1.0, height = 0.5, n = 3000, seed = 1}
print(string.format("plate: %d points, spacing %.4f m, %d boundary loop", cloud:count(), cloud:spacing(),
                    #cloud:boundaries()))
cloud:export(out .. "/plate_points.vtp", {boundaries = true})

if not ps.parameterize then
  print(string.format("wrote %s/ in %.2f s (this build has no parameterization stage)", out, ps.clock() - t0))
  return
end

-- 2. Global conformal parameterization (paper §3): one boundary → a rectangle.
local param = ps.parameterize(cloud)
local info = param:info()
local d = param:distortion()
print(string.format("parameterization: genus %d, %d boundary, %d patch, distortion mean %.4f, %.2f s",
                    info.genus, info.boundaries, info.patches, d.mean, info.seconds))
param:export(out .. "/plate_param.vtp")

-- 3. A meshless Kirchhoff–Love shell (paper §4): aluminium, 2 mm thick, clamped along x = -0.5,
--    the two free corners pulled down by a force that ramps up over 0.1 s and then holds.
if ps.shell then
  -- Geometrically nonlinear Kirchhoff–Love (large rotations): Newton per step, keeping the factored tangent
  -- while it converges fast (reuse_tangent). `nonlinear = false` is the linear model: factored once, each
  -- frame one back-substitution (27.5 mm tip deflection here against 25.9 mm nonlinear: membrane stiffening).
  local shell = ps.shell(param, {E = 7e10, nu = 0.33, thickness = 0.002, density = 2700, nodes = 300,
                                 nonlinear = true, reuse_tangent = true, damping = {mass = 2.0, stiffness = 0}})
  shell:clamp(cloud:select(function(x) return x < -0.5 + 1e-9 end))
  local corners = cloud:select_sphere({0.5, 0.25, 0}, 0.03) + cloud:select_sphere({0.5, -0.25, 0}, 0.03)
  shell:force(corners, function(t) return {0, 0, -2.0 * math.min(t / 0.1, 1.0)} end)
  local frames = 0
  shell:run{dt = 0.005, steps = 100, integrator = "backward_euler", series = out .. "/plate_run.pvd",
            on_frame = function(f) frames = f.index end}
  local tip = cloud:nearest({0.5, 0.25, 0})
  print(string.format("shell: %d nodes, %d frames, tip deflection %.3f mm at t = %.2f s", shell:info().nodes,
                      frames, -1000 * shell:displacement(tip)[3], shell:time()))

  if ps.render then
    ps.render(shell, {file = out .. "/plate_stress.png", width = 1024, height = 768,
                      color = "max_principal_stress", title = "cantilevered plate: max principal stress"})
    ps.render(shell, {file = out .. "/plate_domain.png", width = 1024, height = 768, view = "domain",
                      title = "parameter domain and simulation nodes"})
  end
end
if ps.render then
  ps.render(param, {file = out .. "/plate_checkerboard.png", width = 1024, height = 768, color = "checkerboard",
                    title = "conformal parameterization of the plate"})
end
print(string.format("wrote %s/ in %.2f s", out, ps.clock() - t0))
