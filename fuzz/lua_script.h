#pragma once
// Lua scripts generated from fuzz input by a small grammar of the bound calls (docs/API.md): constructors,
// methods called on whatever a slot holds (the right object, another type, nil), arguments drawn from
// pools of ordinary and hostile values (NaN, ±inf, huge, negative, fractional counts, wrong types, empty
// tables and selections, bad paths, callbacks that fail). Every call runs under pcall, so one script
// makes many calls in any order; an error message is handed to `check_error` (fuzz_lua.cpp).
#include <cstddef>
#include <cstdint>
#include <string>

namespace ps::fuzz {

// The script for one input; files it writes go under `dir` (a directory of this process).
std::string lua_script(const std::uint8_t* data, std::size_t size, const std::string& dir);

}  // namespace ps::fuzz
