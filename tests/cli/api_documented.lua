-- Every bound function is documented in docs/API.md (docs/API.md: "checked by a test that every bound
-- function is documented"): a heading `### ps.name`, `### ps.sub.name` or `### Type:method` per function.
local src = assert(os.getenv("POINTSHELL_SOURCE_DIR"), "POINTSHELL_SOURCE_DIR not set")
local doc = assert(io.open(src .. "/docs/API.md")):read("a")
local documented = {}
for name in doc:gmatch("\n###%s+([%w_%.:]+)") do documented[name] = true end

local missing, count = {}, 0
local function check(name)
  count = count + 1
  if not documented[name] then missing[#missing + 1] = name end
end
local function walk(t, prefix, seen)
  for k, v in pairs(t) do
    if type(k) == "string" and k:sub(1, 1) ~= "_" then
      if type(v) == "function" then check(prefix .. k)
      elseif type(v) == "table" and not seen[v] and k ~= "args" then
        seen[v] = true
        walk(v, prefix .. k .. ".", seen)
      end
    end
  end
end
walk(ps, "ps.", {})
for tname, methods in pairs(ps._types) do
  for k, v in pairs(methods) do
    if type(v) == "function" then check(tname .. ":" .. k) end
  end
end
table.sort(missing)
if #missing > 0 then error("undocumented in docs/API.md: " .. table.concat(missing, ", ")) end
print(string.format("all %d bound functions are documented", count))
