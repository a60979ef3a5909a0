#include "core/render/image.h"

#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace ps::render {

Image from_vtk(vtkImageData* data) {
  require(data != nullptr, "render: no image data");
  int dims[3];
  data->GetDimensions(dims);
  int comps = data->GetNumberOfScalarComponents();
  require(data->GetScalarType() == VTK_UNSIGNED_CHAR && comps >= 1 && comps <= 4,
          "render: image is not 8-bit grey/RGB/RGBA");
  Image im;
  im.width = dims[0];
  im.height = dims[1];
  im.rgb.resize(std::size_t(im.width) * std::size_t(im.height) * 3);
  const auto* src = static_cast<const unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < im.height; ++y) {
    const unsigned char* row = src + std::size_t(im.height - 1 - y) * std::size_t(im.width) * std::size_t(comps);
    for (int x = 0; x < im.width; ++x) {
      const unsigned char* p = row + std::size_t(x) * std::size_t(comps);
      unsigned char* q = &im.rgb[(std::size_t(y) * std::size_t(im.width) + std::size_t(x)) * 3];
      if (comps < 3)
        q[0] = q[1] = q[2] = p[0];
      else
        q[0] = p[0], q[1] = p[1], q[2] = p[2];
    }
  }
  return im;
}

void write_png(const std::string& path, vtkImageData* data) {
  require(file_extension(path) == "png", "image file must end in .png: '" + path + "'");
  write_atomically(path, [&](const std::string& temp) {
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName(temp.c_str());
    writer->SetInputData(data);
    writer->Write();
    require(writer->GetErrorCode() == 0, "could not write PNG '" + path + "'");
  });
}

void write_png(const std::string& path, const Image& image) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(data->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&image.rgb[std::size_t(y) * std::size_t(image.width) * 3], std::size_t(image.width) * 3,
                dst + std::size_t(image.height - 1 - y) * std::size_t(image.width) * 3);
  write_png(path, data);
}

Image read_png(const std::string& path) {
  {
    std::ifstream f(path, std::ios::binary);
    require(bool(f), "cannot open image '" + path + "'");
  }
  vtkNew<vtkPNGReader> reader;
  require(reader->CanReadFile(path.c_str()) != 0, "'" + path + "' is not a PNG file");
  reader->SetFileName(path.c_str());
  reader->Update();
  return from_vtk(reader->GetOutput());
}

ImageDifference compare_images(const Image& a, const Image& b, int threshold) {
  require(a.width == b.width && a.height == b.height,
          "images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
              std::to_string(b.width) + "x" + std::to_string(b.height));
  ImageDifference d;
  std::size_t pixels = std::size_t(a.width) * std::size_t(a.height), bad = 0;
  double sum = 0;
  for (std::size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int e = std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c]));
      sum += e;
      worst = std::max(worst, e);
    }
    d.max_abs = std::max(d.max_abs, worst);
    if (worst > threshold) ++bad;
  }
  d.mean_abs = pixels ? sum / double(3 * pixels) : 0;
  d.differing = pixels ? double(bad) / double(pixels) : 0;
  return d;
}

Image difference_image(const Image& a, const Image& b) {
  require(a.width == b.width && a.height == b.height, "images differ in size");
  Image d = a;
  for (std::size_t i = 0; i < d.rgb.size(); ++i)
    d.rgb[i] = (unsigned char)std::min(255, 4 * std::abs(int(a.rgb[i]) - int(b.rgb[i])));
  return d;
}

}  // namespace ps::render
