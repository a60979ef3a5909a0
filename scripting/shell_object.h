#pragma once
// What a Lua Shell userdata holds (wrap_shell.cpp makes it; wrap_fracture.cpp adds fracture to it).
#include <functional>
#include <memory>
#include <vector>

#include "core/io/point_data.h"
#include "core/param/parameterization.h"
#include "core/pointcloud/cloud.h"
#include "core/shell/shell.h"

namespace ps::lua {

struct ShellObject {
  std::shared_ptr<pointcloud::Cloud> cloud;
  std::shared_ptr<const param::Parameterization> param;
  std::unique_ptr<shell::Shell> shell;
  // What ps.render draws as the paper's markers (Figs. 7, 11): pink balls at constrained points, a blue
  // arrow per point force at its selection's centre, with the force at the current time.
  std::vector<int> constrained;
  struct ForceMarker {
    std::vector<int> points;
    shell::VecSchedule force;
  };
  std::vector<ForceMarker> forces;
  // Set by later stages: extra parameter-domain lines (cracks, io::line_kind::crack) that export_domain
  // writes and the domain view draws; and the stage's own state (wrap_fracture.cpp's Fracture).
  std::function<std::vector<io::Polyline>()> domain_lines;
  std::shared_ptr<void> fracture;
};

// Called by ps.restore with the restored object: a stage whose state came back with the shell (Shell::stage(),
// fracture's cracks) fills in its members above. wrap_fracture.cpp sets it when the module opens.
inline std::function<void(ShellObject&)> restored_stage_hook;

constexpr const char* kShellType = "Shell";

}  // namespace ps::lua
