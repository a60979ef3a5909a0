#pragma once
// RGB images as the renderer writes them and the tests read them back: PNG IO through VTK, and the
// pixel statistics used to compare an image with an expected one.
#include <array>
#include <string>
#include <vector>

#include <vtkSmartPointer.h>

class vtkImageData;

namespace ps::render {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // row-major, row 0 at the top (as in the file), 3 bytes per pixel
  std::array<int, 3> at(int x, int y) const {
    const unsigned char* p = &rgb[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3];
    return {p[0], p[1], p[2]};
  }
};

// From VTK's bottom-up RGB / RGBA / grey image data.
Image from_vtk(vtkImageData* data);
// Writes a PNG atomically (ps::write_atomically: no half-written file, an existing one kept on failure).
void write_png(const std::string& path, const Image& image);
void write_png(const std::string& path, vtkImageData* data);
// Decodes a PNG with vtkPNGReader. Throws ps::Error if the file is missing or not a PNG.
Image read_png(const std::string& path);

// Pixel statistics of a against b (same size required).
struct ImageDifference {
  double mean_abs = 0;        // mean |a - b| over pixels and channels, in 0..255
  double differing = 0;       // fraction of pixels whose largest channel difference exceeds the threshold
  int max_abs = 0;
};
ImageDifference compare_images(const Image& a, const Image& b, int threshold = 32);
// |a - b| per channel, amplified ×4 (for looking at a mismatch).
Image difference_image(const Image& a, const Image& b);

}  // namespace ps::render
