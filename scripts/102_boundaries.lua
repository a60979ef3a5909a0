-- 102: boundary loops — detected on generated shapes, and opened on the bunny as in the paper's Fig. 4
-- (two ear tips and the bottom: 3 boundaries, so 2 holomorphic 1-forms later).
--   pointshell scripts/102_boundaries.lua [bunny00.off]
local function loops(c) return #c:boundaries() end

local shapes = {
  {"torus", ps.shapes.torus{n = 5000}, 0},
  {"sphere", ps.shapes.sphere{n = 4000}, 0},
  {"plate", ps.shapes.plate{n = 2000}, 1},
  {"open cylinder", ps.shapes.cylinder{n = 4000}, 2},
  {"hemisphere with a hole", ps.shapes.hemisphere{n = 4000, hole_deg = 18}, 2},
  {"cylindrical panel", ps.shapes.cylindrical_panel{n = 3000}, 1},
}
for _, s in ipairs(shapes) do
  local got = loops(s[2])
  print(string.format("%-24s %d boundary loops (expected %d)", s[1], got, s[3]))
  assert(got == s[3])
end

local data = os.getenv("POINTSHELL_TEST_DATA")
local path = ps.args[1] or (data and data .. "/data/meshes/bunny00.off")
if not path then
  print("no bunny given: pass the path of bunny00.off (libcgal-demo) to open it as in Fig. 4")
  return
end
local bunny = ps.load(path)
local b = bunny:bounds()
local size = math.sqrt((b.max[1] - b.min[1]) ^ 2 + (b.max[2] - b.min[2]) ^ 2 + (b.max[3] - b.min[3]) ^ 2)
print(string.format("bunny: %d points, %d boundary loops", bunny:count(), loops(bunny)))
assert(loops(bunny) == 0, "the bunny is closed")

-- Ear tips: the highest point, and the highest point a fifth of the model away from it (y is up).
local function highest(c, away)
  local best, by = nil, -math.huge
  for i = 1, c:count() do
    local p = c:position(i)
    local far = true
    if away then
      far = math.sqrt((p[1] - away[1]) ^ 2 + (p[2] - away[2]) ^ 2 + (p[3] - away[3]) ^ 2) > 0.2 * size
    end
    if far and p[2] > by then best, by = p, p[2] end
  end
  return best
end
local ear1 = highest(bunny, nil)
local ear2 = highest(bunny, ear1)
local r = 0.04 * size
local opened = bunny:cut_hole(ear1, r):cut_hole(ear2, r)
local bottom = opened:position(opened:nearest{(b.min[1] + b.max[1]) / 2, b.min[2], (b.min[3] + b.max[3]) / 2})
opened = opened:cut_hole(bottom, 2 * r)
local n = loops(opened)
print(string.format("opened at two ear tips and the bottom: %d points, %d boundary loops", opened:count(), n))
assert(n == 3)
opened:export("out/bunny_opened.vtp", {boundaries = true})
opened:save("out/bunny_opened.ply")
print("wrote out/bunny_opened.vtp (arrays: boundary, boundary_loop)")
