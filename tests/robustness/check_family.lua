-- One robustness family at test size: every seed must give the true loops and genus and a map.
--   pointshell check_family.lua <meshes dir> <family> <first seed> <last seed>
local meshes, name = ps.args[1], ps.args[2]
local first, last = tonumber(ps.args[3]), tonumber(ps.args[4])
assert(meshes and name and first and last, "usage: check_family.lua <meshes dir> <family> <first seed> <last seed>")
local R = dofile((arg[0]:match("^(.*)/") or ".") .. "/../../bench/robustness_families.lua")
local family = assert(R.families[name], "unknown family " .. name)
local failed = {}
for seed = first, last do
  local c, truth = family.make(seed, "small", meshes)
  local res = R.check(c, truth)
  local why = res.ok and "ok" or (res.message .. (truth.detail and (" [" .. truth.detail .. "]") or ""))
  print(string.format("%s seed %d: %s", name, seed, why))
  if not res.ok then failed[#failed + 1] = string.format("seed %d: %s", seed, why) end
end
assert(#failed == 0, name .. ": " .. #failed .. " of " .. (last - first + 1) .. " seeds failed:\n" .. table.concat(failed, "\n"))
