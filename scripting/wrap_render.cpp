// Lua glue for images (docs/API.md "Rendering"): ps.render(obj, {...}) and ps.plot{...}. The object is
// turned into a render::Scene by the builder registered for its type (scripting/scene_source.h); this
// file registers the Cloud's. Options are read here, nothing is computed here.
#include <memory>

#include "core/pointcloud/cloud.h"
#include "core/render/plot.h"
#include "core/render/render.h"
#include "scripting/lua_runtime.h"
#include "scripting/module.h"
#include "scripting/scene_source.h"

namespace ps::lua {

namespace {

render::Camera read_camera(lua_State* L, const Options& opt) {
  render::Camera cam;
  int t = opt.push("camera");
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    return cam;
  }
  if (t == LUA_TSTRING) {
    std::string s = lua_tostring(L, -1);
    lua_pop(L, 1);
    if (s != "auto") throw ArgError("invalid camera '" + s + "', expected \"auto\" or {position =, focal =, up =}");
    return cam;
  }
  if (t != LUA_TTABLE) {
    lua_pop(L, 1);
    throw ArgError("camera must be \"auto\" or a table {position =, focal =, up =}");
  }
  Options c(L, -1, {"position", "focal", "up"});
  if (!c.has("position") && !c.has("focal")) {  // {up = {..}}: automatic framing about that up axis
    if (!c.has("up")) {
      lua_pop(L, 1);
      throw ArgError("camera table needs position and focal, or up (automatic framing)");
    }
    cam.up = c.vec3("up", Vec3::UnitZ());
    cam.up_given = true;
    lua_pop(L, 1);
    if (!(cam.up.allFinite() && cam.up.norm() > 0)) throw ArgError("camera up must be a finite non-zero vector");
    return cam;
  }
  cam.automatic = false;
  if (!c.has("position") || !c.has("focal")) {
    lua_pop(L, 1);
    throw ArgError("camera needs position and focal (and optionally up)");
  }
  cam.position = c.vec3("position", cam.position);
  cam.focal = c.vec3("focal", cam.focal);
  cam.up = c.vec3("up", Vec3::UnitZ());
  lua_pop(L, 1);
  return cam;
}

int l_render(lua_State* L) {
  return guarded(L, "ps.render", [&] {
    check_max_args(L, 2);
    if (lua_isnoneornil(L, 1)) throw ArgError("object to render is missing (a Cloud, Param or Shell)");
    std::string type = lua_type_name(L, 1);
    const SceneBuilder* build = find_scene_source(type);
    if (!build) {
      std::string names;
      for (const auto& n : scene_source_names()) names += (names.empty() ? "" : ", ") + n;
      throw ArgError("cannot render a " + type + " (renderable: " + names + ")");
    }
    Options opt(L, 2, {"file", "width", "height", "color", "view", "camera", "colorbar", "title", "units",
                       "checker_size", "isolines", "background", "antialias", "range", "clip", "supports", "cells",
                       "node"});
    render::ImageOptions o;
    o.file = opt.string("file", "");
    if (o.file.empty()) throw ArgError("option file is required (a .png path)");
    o.width = int(opt.integer("width", o.width));
    o.height = int(opt.integer("height", o.height));
    o.color = opt.string("color", "");
    o.camera = read_camera(L, opt);
    o.colorbar = opt.boolean("colorbar", o.colorbar);
    o.title = opt.string("title", "");
    o.checker_size = opt.number("checker_size", 0);
    if (opt.has("checker_size") && !(o.checker_size > 0)) throw ArgError("checker_size must be positive");
    o.isolines = int(opt.integer("isolines", o.isolines));
    o.background = opt.vec3("background", o.background);
    o.antialias = opt.boolean("antialias", o.antialias);
    if (opt.push("supports") == LUA_TTABLE) {  // {i, j, ...}: those nodes' supports (1-based)
      const lua_Integer n = luaL_len(L, -1);
      if (n == 0) throw ArgError("option supports: an empty list (give node numbers, or true for all)");
      for (lua_Integer k = 1; k <= n; ++k) {
        lua_geti(L, -1, k);
        if (!lua_isinteger(L, -1)) throw ArgError("option supports[" + std::to_string(k) + "] must be a node number");
        const lua_Integer i = lua_tointeger(L, -1);
        lua_pop(L, 1);
        if (i < 1 || i > (lua_Integer(1) << 30)) throw ArgError("option supports[" + std::to_string(k) + "] must be >= 1");
        o.support_nodes.push_back(int(i - 1));
      }
      lua_pop(L, 1);
      o.supports = true;
    } else {
      lua_pop(L, 1);
      o.supports = opt.boolean("supports", o.supports);
    }
    o.cells = opt.boolean("cells", o.cells);
    if (opt.push("range") != LUA_TNIL) {
      Vec2 r = check_vec2(L, -1, "option range", "{min, max}");
      lua_pop(L, 1);
      if (!(r.x() < r.y())) throw ArgError("option range must be {min, max} with min < max");
      o.range_min = r.x(), o.range_max = r.y();
    } else {
      lua_pop(L, 1);
    }
    o.clip = opt.number("clip", 0);
    if (!(o.clip >= 0 && o.clip < 50)) throw ArgError("option clip must be a percentage in [0, 50)");
    SceneRequest request;
    request.view = opt.choice("view", "surface", {"surface", "domain"}) == "domain" ? render::View::domain
                                                                                      : render::View::surface;
    request.color = o.color;
    if (opt.has("node")) {
      const int node = opt.integer("node", 1);
      if (node < 1) throw ArgError("option node must be a node number >= 1");
      request.node = int(node - 1);
    }
    render::Scene scene = (*build)(L, 1, request);
    scene.view = request.view;
    if (opt.has("units")) {
      std::string field = o.color.empty() ? scene.default_color : o.color;
      scene.units[field] = opt.string("units", "");
      if (field.empty()) throw ArgError("units needs color (the field the units belong to)");
    }
    render::RenderInfo info = render::render_png(scene, o);
    lua_newtable(L);
    set_field(L, "file", o.file);
    set_field(L, "width", double(o.width));
    set_field(L, "height", double(o.height));
    set_field(L, "field", info.field);
    set_field(L, "min", info.min);
    set_field(L, "max", info.max);
    set_field(L, "points", double(info.points));
    if (info.checker_size > 0) set_field(L, "checker_size", info.checker_size);
    if (!info.label.empty()) set_field(L, "label", info.label);
    set_field(L, "seconds", info.seconds);
    return 1;
  });
}

std::vector<double> number_list(lua_State* L, int idx, const std::string& what) {
  idx = lua_absindex(L, idx);
  if (lua_type(L, idx) != LUA_TTABLE) throw ArgError(what + " must be a list of numbers");
  std::vector<double> v;
  std::size_t n = lua_rawlen(L, idx);
  for (std::size_t i = 1; i <= n; ++i) {
    lua_rawgeti(L, idx, lua_Integer(i));
    int isnum = 0;
    double x = lua_tonumberx(L, -1, &isnum);
    lua_pop(L, 1);
    if (!isnum) throw ArgError(what + "[" + std::to_string(i) + "] is not a number");
    v.push_back(x);
  }
  return v;
}

int l_plot(lua_State* L) {
  return guarded(L, "ps.plot", [&] {
    check_max_args(L, 1);
    if (lua_type(L, 1) != LUA_TTABLE) throw ArgError("expected a table {file =, series = {...}, ...}");
    Options opt(L, 1, {"file", "title", "x_label", "y_label", "log_x", "log_y", "width", "height", "series"});
    render::PlotOptions o;
    o.file = opt.string("file", "");
    if (o.file.empty()) throw ArgError("option file is required (a .png path)");
    o.title = opt.string("title", "");
    o.x_label = opt.string("x_label", "");
    o.y_label = opt.string("y_label", "");
    o.log_x = opt.boolean("log_x", false);
    o.log_y = opt.boolean("log_y", false);
    o.width = int(opt.integer("width", o.width));
    o.height = int(opt.integer("height", o.height));
    if (opt.push("series") != LUA_TTABLE) {
      lua_pop(L, 1);
      throw ArgError("option series is required: a list of {name =, x = {...}, y = {...}}");
    }
    int list = lua_gettop(L);
    std::size_t n = lua_rawlen(L, list);
    for (std::size_t i = 1; i <= n; ++i) {
      std::string what = "series[" + std::to_string(i) + "]";
      if (lua_rawgeti(L, list, lua_Integer(i)) != LUA_TTABLE) throw ArgError(what + " must be a table {name =, x =, y =}");
      Options s(L, -1, {"name", "x", "y"});
      render::Series sr;
      sr.name = s.string("name", "");
      s.push("x");
      sr.x = number_list(L, -1, what + ".x");
      lua_pop(L, 1);
      s.push("y");
      sr.y = number_list(L, -1, what + ".y");
      lua_pop(L, 1);
      lua_pop(L, 1);
      o.series.push_back(std::move(sr));
    }
    lua_pop(L, 1);
    render::plot_png(o);
    return 0;
  });
}

// The Cloud's scene: its points and normals (estimated if the file had none); x/y/z need no arrays, and
// "boundary" colours the boundary loops.
render::Scene cloud_scene(lua_State* L, int idx, const SceneRequest& request) {
  auto& cloud = check_object<pointcloud::Cloud>(L, idx, "Cloud", "object");
  if (request.view == render::View::domain)
    throw ArgError("a Cloud has no parameter domain: render its parameterization, "
                   "ps.render(ps.parameterize(cloud), {view = \"domain\", ...})");
  render::Scene s;
  s.view = render::View::surface;
  s.points.positions = cloud.positions();
  s.points.normals = cloud.normals();
  s.default_color = "z";
  // The boundary loops only when asked for (the stage is not computed for other fields): 0 inside, k on loop k.
  if (request.color == "boundary") {
    std::vector<double> loop(cloud.size(), 0.0);
    const auto& loops = cloud.boundaries().loops;
    for (std::size_t k = 0; k < loops.size(); ++k)
      for (int i : loops[k]) loop[std::size_t(i)] = double(k + 1);
    s.points.add_scalar("boundary", loop);
  }
  return s;
}

}  // namespace

void open_render(lua_State* L) {
  static const luaL_Reg fns[] = {{"render", l_render}, {"plot", l_plot}, {nullptr, nullptr}};
  register_functions(L, nullptr, fns);
  register_scene_source("Cloud", cloud_scene);
}

}  // namespace ps::lua
