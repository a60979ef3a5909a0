// A 100-frame series writes a .pvd plus frames that VTK's own XML readers load
// back with the right arrays and values (synthetic frames here; shells' run writes through the same
// PvdWriter).
#include <gtest/gtest.h>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>

#include <filesystem>

#include "core/common/error.h"
#include "core/io/pvd.h"

namespace ps::io {
namespace {

namespace fs = std::filesystem;

constexpr int kPoints = 50;

PointData frame_at(int f, double t) {
  PointData d;
  Points disp;
  std::vector<double> stress;
  for (int i = 0; i < kPoints; ++i) {
    Vec3 base(std::cos(0.1 * i), std::sin(0.1 * i), 0.02 * i);
    Vec3 u(0, 0, 0.01 * i * t);
    d.positions.push_back(base + u);
    disp.push_back(u);
    stress.push_back(1000.0 * f + i);
  }
  d.add_vectors("displacement", disp);
  d.add_scalar("max_principal_stress", stress);
  return d;
}

TEST(Pvd, HundredFramesRoundTripThroughVtkReaders) {
  fs::path dir = fs::current_path() / "pvd-test-out";
  fs::remove_all(dir);
  PvdWriter w((dir / "run.pvd").string());
  const double dt = 0.01;
  for (int f = 1; f <= 100; ++f) {
    std::string file = w.add(f * dt, frame_at(f, f * dt));
    char expect[32];
    std::snprintf(expect, sizeof expect, "run_%04d.vtp", f);
    EXPECT_EQ(fs::path(file).filename().string(), expect);
  }
  EXPECT_EQ(w.frames(), 100u);

  // The collection, parsed by VTK's XML parser.
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName((dir / "run.pvd").string().c_str());
  ASSERT_TRUE(parser->Parse());
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_STREQ(root->GetAttribute("type"), "Collection");
  vtkXMLDataElement* coll = root->FindNestedElementWithName("Collection");
  ASSERT_NE(coll, nullptr);
  ASSERT_EQ(coll->GetNumberOfNestedElements(), 100);
  for (int f = 1; f <= 100; ++f) {
    vtkXMLDataElement* e = coll->GetNestedElement(f - 1);
    double t = -1;
    ASSERT_TRUE(e->GetScalarAttribute("timestep", t));
    EXPECT_DOUBLE_EQ(t, f * dt);
    std::string file = (dir / e->GetAttribute("file")).string();  // relative to the .pvd
    ASSERT_TRUE(fs::exists(file)) << file;

    // Each frame, loaded by VTK's PolyData reader: the points and both arrays with their values.
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_GE(poly->GetNumberOfPoints(), kPoints);
    vtkDataArray* disp = poly->GetPointData()->GetArray("displacement");
    vtkDataArray* stress = poly->GetPointData()->GetArray("max_principal_stress");
    ASSERT_NE(disp, nullptr);
    ASSERT_NE(stress, nullptr);
    ASSERT_EQ(disp->GetNumberOfComponents(), 3);
    ASSERT_EQ(stress->GetNumberOfComponents(), 1);
    PointData expected = frame_at(f, f * dt);
    for (int i = 0; i < kPoints; i += 7) {
      double p[3];
      poly->GetPoint(i, p);
      EXPECT_NEAR(p[2], expected.positions[std::size_t(i)].z(), 1e-12);
      EXPECT_NEAR(disp->GetComponent(i, 2), 0.01 * i * f * dt, 1e-12);
      EXPECT_DOUBLE_EQ(stress->GetComponent(i, 0), 1000.0 * f + i);
    }
  }

  // Our own reader agrees.
  auto entries = read_pvd((dir / "run.pvd").string());
  ASSERT_EQ(entries.size(), 100u);
  EXPECT_DOUBLE_EQ(entries[41].time, 42 * dt);
  EXPECT_EQ(fs::path(entries[41].file).filename().string(), "run_0042.vtp");
}

TEST(Pvd, EveryPrefixIsAValidSeries) {
  fs::path dir = fs::current_path() / "pvd-test-prefix";
  fs::remove_all(dir);
  PvdWriter w((dir / "partial.pvd").string());
  for (int f = 1; f <= 3; ++f) {
    w.add(f, frame_at(f, f));
    EXPECT_EQ(read_pvd((dir / "partial.pvd").string()).size(), std::size_t(f));
  }
}

TEST(Pvd, BadInputIsAClearError) {
  EXPECT_THROW(PvdWriter("run.vtp"), Error);
  fs::path dir = fs::current_path() / "pvd-test-bad";
  PvdWriter w((dir / "s.pvd").string());
  w.add(1.0, frame_at(1, 1.0));
  try {
    w.add(1.0, frame_at(2, 1.0));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("must increase"), std::string::npos);
  }
  EXPECT_THROW(w.add(NAN, frame_at(2, 1.0)), Error);
  EXPECT_EQ(read_pvd((dir / "s.pvd").string()).size(), 1u);  // the failed frames left it as it was
  EXPECT_THROW(read_pvd((dir / "missing.pvd").string()), Error);
}

}  // namespace
}  // namespace ps::io
