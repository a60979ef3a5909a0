#pragma once
// How ps.render turns a Lua object into a render::Scene: one builder per Lua type name ("Cloud", "Param",
// "Shell"), registered by the wrap file that owns the type (from its open_<stage>). ps.render looks the
// object's type up here, so adding a renderable type needs no change in wrap_render.cpp.
// Header-only (no link dependency): a wrap file can include it whether or not ps_render is built.
#include <lua.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/render/scene.h"

namespace ps::lua {

// What the script asked for: builders fill only what the view and the field need (e.g. compute stress
// only when colouring by it).
struct SceneRequest {
  render::View view = render::View::surface;
  std::string color;  // field name as given ("" = the builder's default, Scene::default_color)
  int node = -1;      // `node` option (0-based): a Shell's "shape_function" field shows φ of this node
};

// Builds the scene of the object at stack index `idx` (absolute). Throws ps::Error (or ArgError) when the
// object cannot show that view ("a Cloud has no parameter domain ...").
using SceneBuilder = std::function<render::Scene(lua_State* L, int idx, const SceneRequest& request)>;

inline std::map<std::string, SceneBuilder>& scene_sources() {
  static std::map<std::string, SceneBuilder> sources;
  return sources;
}

// Registers (or replaces) the builder for userdata whose metatable is named `type_name`.
inline void register_scene_source(const std::string& type_name, SceneBuilder builder) {
  scene_sources()[type_name] = std::move(builder);
}

inline const SceneBuilder* find_scene_source(const std::string& type_name) {
  auto it = scene_sources().find(type_name);
  return it == scene_sources().end() ? nullptr : &it->second;
}

inline std::vector<std::string> scene_source_names() {
  std::vector<std::string> names;
  for (const auto& [name, builder] : scene_sources()) names.push_back(name);
  return names;
}

// The type name of a Lua value: a userdata's metatable __name ("Cloud"), else the basic type name.
inline std::string lua_type_name(lua_State* L, int idx) {
  std::string name = luaL_typename(L, idx);
  if (luaL_getmetafield(L, idx, "__name") != LUA_TNIL) {
    if (lua_type(L, -1) == LUA_TSTRING) name = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  return name;
}

}  // namespace ps::lua
