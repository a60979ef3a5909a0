-- Bad input, one case per run (tests/cli/CMakeLists.txt): writes the bad file, then asks pointshell for it.
-- Every case must end in a clear error naming the problem, never a crash.
local case = ps.args[1]
local dir = "bad-input"
os.execute("mkdir -p " .. dir)

local function write(name, text)
  local f = assert(io.open(dir .. "/" .. name, "wb"))
  f:write(text)
  f:close()
  return dir .. "/" .. name
end

local cases = {}
function cases.missing_file() ps.load(dir .. "/nope.ply") end
function cases.empty_file() ps.load(write("empty.ply", "")) end
function cases.unknown_format() ps.load(write("points.stl", "solid x\n")) end
function cases.truncated_ply()
  -- A binary PLY whose header promises 1000 vertices but whose body holds 10.
  local header = "ply\nformat binary_little_endian 1.0\nelement vertex 1000\n" ..
                 "property float x\nproperty float y\nproperty float z\nend_header\n"
  ps.load(write("truncated.ply", header .. string.rep(string.pack("<fff", 1, 2, 3), 10)))
end
function cases.nan_coordinates() ps.load(write("nan.xyz", "0 0 0\n1 nan 0\n0 1 0\n")) end
function cases.inf_coordinates()
  ps.load(write("inf.off", "OFF\n4 0 0\n0 0 0\n1 0 0\ninf 1 0\n0 0 1\n"))
end
function cases.bad_xyz() ps.load(write("garbage.xyz", "hello world\nthis is not\n")) end
function cases.directory() ps.load(dir) end
function cases.broken_vtp() ps.load(write("broken.vtp", "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"><Poly")) end
function cases.empty_obj() ps.load(write("empty_obj.obj", "# no vertices here\n")) end
function cases.duplicates()
  local c = ps.load(write("dups.xyz", "0 0 0\n1 0 0\n0 0 0\n0 1 0\n1 0 0\n"))
  print("count " .. c:count())
end
function cases.wrong_argument_type() ps.load(42) end
function cases.cloud_nan() ps.cloud({{0, 0, 0}, {1, 0 / 0, 0}, {0, 1, 0}}) end
function cases.cloud_bad_entry() ps.cloud({{0, 0, 0}, {1, 0}}) end
function cases.cloud_empty() ps.cloud({}) end
function cases.unknown_option() ps.shapes.torus{radius = 2} end
function cases.integer_out_of_range() ps.shapes.torus{n = 2^40} end
function cases.bad_choice() ps.shapes.sphere{n = 100}:estimate_normals{method = "svd"} end
function cases.index_out_of_range() ps.shapes.sphere{n = 100}:position(0) end
function cases.too_few_points()
  ps.load(write("few.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0.1\n")):estimate_normals{k = 16}
end
function cases.bad_vector() ps.shapes.sphere{n = 100}:select_sphere({0, 0}, 1) end
function cases.bad_radius() ps.shapes.sphere{n = 100}:cut_hole({0, 0, 1}, -1) end
function cases.callback_error()
  ps.shapes.sphere{n = 100}:select(function(x, y, z) error("inside the predicate") end)
end
function cases.save_intact()
  -- A failed save must leave the file already there untouched.
  local c = ps.shapes.sphere{n = 100}
  c:save(dir .. "/keep.xyz")
  local before = io.open(dir .. "/keep.xyz"):read("a")
  local ok = pcall(function() c:save(dir .. "/keep.stl") end)
  assert(not ok)
  assert(io.open(dir .. "/keep.xyz"):read("a") == before)
  print("old file intact")
  c:save(dir .. "/keep.stl")
end
function cases.render_range()
  ps.render(ps.shapes.sphere{n = 200}, {file = dir .. "/range.png", color = "z", range = {1}})
end

local f = cases[case]
if not f then error("unknown case " .. tostring(case)) end
f()
