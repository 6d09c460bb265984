// LinePlot to bytes through cairo's surfaces, and to a file through a temporary and a rename.
#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include "line_plot_drawing.h"

namespace mpcgen::sim {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cairo: ") + what + ": " + cairo_status_to_string(status));
}

bool ends_with(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), s.end() - suffix.size(),
                    [](char lower, char c) { return std::tolower(static_cast<unsigned char>(c)) == lower; });
}

}  // namespace

PlotFormat plot_format_of(const std::string& file) {
  if (ends_with(file, ".svg")) return PlotFormat::kSvg;
  if (ends_with(file, ".pdf")) return PlotFormat::kPdf;
  return PlotFormat::kPng;
}

std::string encode_plot(const LinePlot& plot, PlotFormat format) {
  constexpr int kMinSize = 64, kMaxSize = 8192;
  if (plot.width < kMinSize || plot.width > kMaxSize || plot.height < kMinSize || plot.height > kMaxSize)
    throw std::invalid_argument("plot size " + std::to_string(plot.width) + "x" + std::to_string(plot.height) +
                                " is outside " + std::to_string(kMinSize) + ".." + std::to_string(kMaxSize) + " pixels");
  std::string bytes;
  Surface surface;
  switch (format) {
    case PlotFormat::kPng:
      surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, plot.width, plot.height));
      break;
    case PlotFormat::kSvg:
      surface.reset(cairo_svg_surface_create_for_stream(append_to_string, &bytes, plot.width, plot.height));
      break;
    case PlotFormat::kPdf:
      surface.reset(cairo_pdf_surface_create_for_stream(append_to_string, &bytes, plot.width, plot.height));
      // No creation date: the same plot gives the same bytes.
      cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, "");
      break;
  }
  check(cairo_surface_status(surface.get()), "creating the surface");
  {
    Context cr(cairo_create(surface.get()));
    draw_line_plot(cr.get(), plot);
    check(cairo_status(cr.get()), "drawing the plot");
  }
  if (format == PlotFormat::kPng) {
    check(cairo_surface_write_to_png_stream(surface.get(), append_to_string, &bytes), "encoding the PNG");
  } else {
    cairo_surface_finish(surface.get());  // flushes the document into `bytes`
    check(cairo_surface_status(surface.get()), "finishing the document");
  }
  return bytes;
}

namespace {

void write_atomically(const std::string& file, const std::string& bytes) {
  const std::string temporary = file + ".tmp." + std::to_string(::getpid());
  auto fail = [&](int error) {
    std::remove(temporary.c_str());
    throw std::runtime_error(file + ": cannot write the plot: " + std::strerror(error));
  };
  std::FILE* out = std::fopen(temporary.c_str(), "wb");
  if (!out) fail(errno);
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
  const int write_error = errno;
  if (std::fclose(out) != 0 || !written) fail(written ? errno : write_error);
  if (std::rename(temporary.c_str(), file.c_str()) != 0) fail(errno);
}

}  // namespace

void write_plot_png(const std::string& file, const LinePlot& plot) {
  write_atomically(file, encode_plot(plot, PlotFormat::kPng));
}

void write_plot(const std::string& file, const LinePlot& plot) {
  write_atomically(file, encode_plot(plot, plot_format_of(file)));
}

}  // namespace mpcgen::sim
