-- 101: point clouds — generate, load, inspect, save.
--   pointshell scripts/101_point_clouds.lua [model.off]
-- Without an argument it uses libcgal-demo's bunny when the tests extracted it, else a generated sphere.
-- Image: 101_cloud.png
local data = os.getenv("POINTSHELL_TEST_DATA")
local path = ps.args[1] or (data and data .. "/data/meshes/bunny00.off")

local c
if path then
  c = ps.load(path)
  print(string.format("%s: %d points", path, c:count()))
  if path:match("bunny00") then assert(c:count() == 37706, "bunny00.off has 37,706 vertices") end
else
  c = ps.shapes.sphere{radius = 1, n = 5000}
  print("generated sphere: " .. c:count() .. " points")
end
local b = c:bounds()
print(string.format("bounds: (%.3f %.3f %.3f) .. (%.3f %.3f %.3f)", b.min[1], b.min[2], b.min[3],
                    b.max[1], b.max[2], b.max[3]))
print(string.format("spacing (mean nearest-neighbour distance): %.5f", c:spacing()))

-- Normals: estimated on first use when the file has none.
local n = c:normal(1)
print(string.format("normal of point 1: (%.3f %.3f %.3f)", n[1], n[2], n[3]))
assert(math.abs(n[1] ^ 2 + n[2] ^ 2 + n[3] ^ 2 - 1) < 1e-9)

-- Selections and a lower-density copy.
local top = c:select(function(x, y, z) return y > b.max[2] - 0.1 * (b.max[2] - b.min[2]) end)
print(string.format("points in the top tenth: %d", #top))
local coarse = c:resample{spacing = 2 * c:spacing()}
print(string.format("resampled to spacing %.5f: %d points", coarse:spacing(), coarse:count()))
assert(math.abs(coarse:spacing() / (2 * c:spacing()) - 1) < 0.15)

coarse:save("out/coarse.ply")
assert(ps.load("out/coarse.ply"):count() == coarse:count())
c:export("out/cloud.vtp")
print("wrote out/coarse.ply and out/cloud.vtp")

-- A cloud from the script's own coordinates (a ring of 100 points plus one repeated: merged).
local ring = {}
for i = 1, 100 do
  local a = 2 * math.pi * i / 100
  ring[i] = {math.cos(a), math.sin(a), 0}
end
ring[101] = {ring[1][1], ring[1][2], ring[1][3]}
local own = ps.cloud(ring)
assert(own:count() == 100, "ps.cloud: expected the duplicate merged, got " .. own:count())
local p50 = own:position(50)
assert(math.abs(p50[1] - ring[50][1]) < 1e-15 and math.abs(p50[2] - ring[50][2]) < 1e-15)
print(string.format("ps.cloud: %d points from a Lua list", own:count()))
ps.render(c, {file = "out/101_cloud.png", width = 800, height = 600, title = "A loaded cloud, coloured by height"})
