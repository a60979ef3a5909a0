-- 204: images of a parameterization (ps.render on a Param): the checkerboard of (θ1, θ2) on the surface
-- (squares stay square on a conformal map) and the parameter domain coloured by patch and by λ.
--   pointshell scripts/204_param_images.lua
-- Image: param_checkerboard.png
-- Image: param_domain_patch.png
-- Image: param_domain_lambda.png
local c = ps.shapes.cylinder{radius = 1, length = 3, n = 3000}
local p = ps.parameterize(c)
ps.render(p, {file = "out/param_checkerboard.png", width = 640, height = 480})
ps.render(p, {file = "out/param_domain_patch.png", view = "domain", color = "patch", width = 640, height = 480})
ps.render(p, {file = "out/param_domain_lambda.png", view = "domain", color = "lambda", width = 640, height = 480})
for _, f in ipairs{"out/param_checkerboard.png", "out/param_domain_patch.png", "out/param_domain_lambda.png"} do
  local h = assert(io.open(f, "rb"), f .. " was not written")
  assert(h:read(8) == "\137PNG\r\n\26\n", f .. " is not a PNG")
  h:close()
  print("wrote " .. f)
end
