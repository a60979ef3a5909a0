-- 103: lazy stages — a scene computes only what it asks for.
-- Image: 103_sphere.png
local c = ps.shapes.sphere{n = 2000}
c:save("out/bare.xyz")                 -- with the generator's normals
local f = assert(io.open("out/bare.xyz"))
local lines = {}
for line in f:lines() do lines[#lines + 1] = line:match("^(%S+ %S+ %S+)") end
f:close()
f = assert(io.open("out/positions_only.xyz", "w"))
f:write(table.concat(lines, "\n"), "\n")
f:close()

local before = ps.stage_counts()
local loaded = ps.load("out/positions_only.xyz")
loaded:save("out/copy.ply")
local after = ps.stage_counts()
for _, stage in ipairs{"kdtree", "neighbours", "normals"} do
  assert((after[stage] or 0) == (before[stage] or 0), stage .. " was computed by load + save")
end
print("load + save computed no kd-tree, neighbours or normals")

local n0 = ps.stage_count("neighbours")
loaded:boundaries{k = 16}
loaded:boundaries{k = 16}
assert(ps.stage_count("neighbours") == n0 + 1)
assert(ps.stage_count("normals") == 1 + (before.normals or 0), "normals estimated once, for the boundaries")
loaded:boundaries{k = 30}
assert(ps.stage_count("neighbours") == n0 + 2, "changing k recomputes the neighbours once")
print("boundaries at k = 16 twice, then k = 30: neighbours computed twice, normals once")
ps.render(c, {file = "out/103_sphere.png", width = 640, height = 480, title = "A 2,000-point sphere"})
