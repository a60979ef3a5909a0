// libFuzzer harness of the Lua API (fuzz/README.md): each input becomes a script of bound calls
// (lua_script.h) run in a fresh Lua state with the `ps` module. A binding may fail only with a clear
// message: an error that is a C++ library exception passed through (std::bad_alloc, vector::..., stoi, an
// unknown error) aborts like a crash. POINTSHELL_FUZZ_PRINT=1 prints each script (to replay a crash).
#include <lua.hpp>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "fuzz/fuzz_input.h"
#include "fuzz/lua_script.h"
#include "scripting/module.h"

namespace {

// Texts of C++ library exceptions: a binding let one through instead of naming the problem.
int check_error(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (!msg) return 0;
  for (const char* leak : {"std::", "bad_alloc", "vector::", "basic_string", "_M_", "stoi", "stod", "stoul",
                           "map::at", "bad_function_call", "unknown error", "bad_optional", "bad_variant"})
    if (std::strstr(msg, leak)) {
      std::cerr << "fuzz_lua: a C++ library exception reached the script: " << msg << "\n";
      std::abort();
    }
  return 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir = [] {
    const std::string d = ps::fuzz::input_dir() + "/pointshell-fuzz-lua-" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  const std::string script = ps::fuzz::lua_script(data, size, dir);
  if (std::getenv("POINTSHELL_FUZZ_PRINT")) std::cerr << script << "\n";
  return ps::fuzz::expect_clean([&] {
    lua_State* L = luaL_newstate();
    luaL_openlibs(L);
    ps::lua::open_pointshell(L, {});
    lua_register(L, "check_error", check_error);
    if (luaL_loadbuffer(L, script.data(), script.size(), "=fuzz") != LUA_OK || lua_pcall(L, 0, 0, 0) != LUA_OK) {
      std::cerr << "fuzz_lua: the generated script failed outside its pcalls: " << lua_tostring(L, -1) << "\n"
                << script << "\n";
      std::abort();
    }
    lua_close(L);
  });
}
