/// \file SvgCanvas.h
/// A small SVG writer for the table plane: a grid of panels, each mapping a window of
/// (x, z) metres onto the page with +z up and -x to the left, as the paper's figures.
#pragma once

#include <Eigen/Core>
#include <sstream>
#include <string>
#include <vector>

namespace cgrasp::cli {

/// The paper's section colours: section 1 black, 2 red, 3 green.
/// `text` with the five characters XML reserves written as entities.
std::string xmlEscape(const std::string& text);

const char* sectionColour(int section);

struct SvgStyle {
  std::string stroke = "black";
  double width = 1.5;  ///< stroke width in pixels
  std::string fill = "none";
  double opacity = 1.0;
  bool dashed = false;
};

class SvgCanvas {
 public:
  /// A page of `columns` x `rows` panels, each `panel_pixels` square.
  SvgCanvas(int columns, int rows, double panel_pixels = 320.0);

  /// Selects panel `index` (row-major) showing the square window centred on `centre`
  /// with half-width `half_extent` metres, titled `title`.
  void beginPanel(int index, const Eigen::Vector2d& centre, double half_extent,
                  const std::string& title);

  void polyline(const std::vector<Eigen::Vector2d>& points, const SvgStyle& style);
  void polygon(const std::vector<Eigen::Vector2d>& points, const SvgStyle& style);
  void circle(const Eigen::Vector2d& centre, double radius, const SvgStyle& style);
  void dot(const Eigen::Vector2d& centre, double pixels, const std::string& colour);
  void label(const Eigen::Vector2d& at, const std::string& text, const std::string& colour);

  /// Pixels per metre of the current panel, for strokes drawn at true size.
  double pixels(double metres) const { return metres * pixels_per_metre_; }

  std::string str() const;
  /// Writes the page; throws InputError naming the path when it cannot be written.
  void save(const std::string& path) const;

 private:
  Eigen::Vector2d toPage(const Eigen::Vector2d& p) const;
  std::string styleAttributes(const SvgStyle& style) const;

  int columns_, rows_;
  double panel_;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double pixels_per_metre_ = 1.0;
  std::ostringstream body_;
};

}  // namespace cgrasp::cli
