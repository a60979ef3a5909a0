// A scene that writes no image never creates a GL context; the
// first image creates exactly one, and later images of other sizes reuse it. Its own program, so that
// the process starts without a context.
#include <gtest/gtest.h>

#include <lua.hpp>

#include "core/common/stage.h"
#include "core/render/gl_context.h"
#include "core/render/image.h"
#include "render_test_util.h"
#include "scripting/module.h"

namespace ps::render {
namespace {

TEST(RenderContext, CreatedOnlyForImagesAndReused) {
  test::no_display();
  ASSERT_FALSE(GlContext::exists());
  lua_State* L = luaL_newstate();
  luaL_openlibs(L);
  lua::open_pointshell(L, {});
  const std::string dir = test::out_dir();
  // A scene that builds clouds, queries them and exports data, but asks for no image.
  ASSERT_EQ(luaL_dostring(L, ("local c = ps.shapes.torus{R = 2, r = 1, n = 3000}\n"
                              "assert(c:count() == 3000)\n"
                              "local s = c:spacing()\n"
                              "c:save('" + dir + "/no_image.vtp')\n"
                              "assert(ps.stage_count('gl_context') == 0)\n")
                                 .c_str()),
            LUA_OK)
      << lua_tostring(L, -1);
  EXPECT_EQ(stage_count("gl_context"), 0);
  EXPECT_FALSE(GlContext::exists());

  ASSERT_EQ(luaL_dostring(L, ("local c = ps.shapes.torus{R = 2, r = 1, n = 3000}\n"
                              "ps.render(c, {file = '" + dir + "/ctx_a.png', width = 200, height = 150})\n"
                              "ps.render(c, {file = '" + dir + "/ctx_b.png', width = 333, height = 120})\n"
                              "ps.plot{file = '" + dir + "/ctx_c.png', width = 300, height = 200,\n"
                              "        series = {{name = 'a', x = {1, 2}, y = {3, 4}}}}\n"
                              "assert(ps.stage_count('gl_context') == 1)\n")
                                 .c_str()),
            LUA_OK)
      << lua_tostring(L, -1);
  lua_close(L);
  EXPECT_EQ(stage_count("gl_context"), 1);
  EXPECT_TRUE(GlContext::exists());
  EXPECT_EQ(read_png(dir + "/ctx_a.png").width, 200);
  Image b = read_png(dir + "/ctx_b.png");
  EXPECT_EQ(b.width, 333);
  EXPECT_EQ(b.height, 120);
  EXPECT_EQ(read_png(dir + "/ctx_c.png").height, 200);
}

}  // namespace
}  // namespace ps::render
