#pragma once
// Runs Lua chunks the way a scenario runs them (a fresh state with the pointshell module), for the render
// tests that drive the whole pipeline from a script.
#include <lua.hpp>

#include <cmath>
#include <initializer_list>
#include <map>
#include <string>

#include "scripting/module.h"

namespace ps::render::test {

struct LuaRun {
  std::string error;                      // "" on success
  std::map<std::string, double> globals;  // the requested numeric globals (NaN when unset)
};

// Runs `code`; on success reads the numeric globals named in `globals`.
inline LuaRun run_lua(const std::string& code, std::initializer_list<const char*> globals = {}) {
  lua_State* L = luaL_newstate();
  luaL_openlibs(L);
  lua::open_pointshell(L, {});
  LuaRun out;
  if (luaL_dostring(L, code.c_str()) != LUA_OK) {
    out.error = lua_tostring(L, -1);
  } else {
    for (const char* name : globals) {
      lua_getglobal(L, name);
      out.globals[name] = lua_isnumber(L, -1) ? lua_tonumber(L, -1) : NAN;
      lua_pop(L, 1);
    }
  }
  lua_close(L);
  return out;
}

}  // namespace ps::render::test
