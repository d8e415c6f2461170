#include "SvgCanvas.h"

#include <fstream>

#include "cgrasp/common/InputError.h"

namespace cgrasp::cli {

std::string xmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

const char* sectionColour(int section) {
  static const char* const colours[] = {"black", "#d62728", "#2ca02c", "#1f77b4", "#9467bd"};
  return colours[section % 5];
}

SvgCanvas::SvgCanvas(int columns, int rows, double panel_pixels)
    : columns_(columns), rows_(rows), panel_(panel_pixels) {
  body_.precision(5);
  body_ << std::fixed;
}

void SvgCanvas::beginPanel(int index, const Eigen::Vector2d& centre, double half_extent,
                           const std::string& title) {
  origin_x_ = (index % columns_) * panel_;
  origin_y_ = (index / columns_) * panel_;
  centre_ = centre;
  pixels_per_metre_ = 0.5 * (panel_ - 30.0) / half_extent;
  body_ << "<rect x=\"" << origin_x_ + 2 << "\" y=\"" << origin_y_ + 2 << "\" width=\""
        << panel_ - 4 << "\" height=\"" << panel_ - 4 << "\" fill=\"white\" stroke=\"#bbbbbb\"/>\n";
  body_ << "<text x=\"" << origin_x_ + 8 << "\" y=\"" << origin_y_ + 18
        << "\" font-family=\"sans-serif\" font-size=\"13\">" << xmlEscape(title) << "</text>\n";
}

Eigen::Vector2d SvgCanvas::toPage(const Eigen::Vector2d& p) const {
  // Table (x, z) seen from above with the arm pointing up the page: +z up, +x right.
  const double u = origin_x_ + 0.5 * panel_ + (p.x() - centre_.x()) * pixels_per_metre_;
  const double v = origin_y_ + 0.5 * panel_ + 10.0 - (p.y() - centre_.y()) * pixels_per_metre_;
  return {u, v};
}

std::string SvgCanvas::styleAttributes(const SvgStyle& s) const {
  std::ostringstream os;
  os << "stroke=\"" << s.stroke << "\" stroke-width=\"" << s.width << "\" fill=\"" << s.fill
     << "\"";
  if (s.opacity < 1.0) os << " opacity=\"" << s.opacity << "\"";
  if (s.dashed) os << " stroke-dasharray=\"5,4\"";
  os << " stroke-linecap=\"round\" stroke-linejoin=\"round\"";
  return os.str();
}

void SvgCanvas::polyline(const std::vector<Eigen::Vector2d>& points, const SvgStyle& style) {
  body_ << "<polyline points=\"";
  for (const auto& p : points) {
    const Eigen::Vector2d q = toPage(p);
    body_ << q.x() << "," << q.y() << " ";
  }
  body_ << "\" " << styleAttributes(style) << "/>\n";
}

void SvgCanvas::polygon(const std::vector<Eigen::Vector2d>& points, const SvgStyle& style) {
  body_ << "<polygon points=\"";
  for (const auto& p : points) {
    const Eigen::Vector2d q = toPage(p);
    body_ << q.x() << "," << q.y() << " ";
  }
  body_ << "\" " << styleAttributes(style) << "/>\n";
}

void SvgCanvas::circle(const Eigen::Vector2d& centre, double radius, const SvgStyle& style) {
  const Eigen::Vector2d c = toPage(centre);
  body_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\""
        << radius * pixels_per_metre_ << "\" " << styleAttributes(style) << "/>\n";
}

void SvgCanvas::dot(const Eigen::Vector2d& centre, double pixels, const std::string& colour) {
  const Eigen::Vector2d c = toPage(centre);
  body_ << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << pixels << "\" fill=\""
        << colour << "\"/>\n";
}

void SvgCanvas::label(const Eigen::Vector2d& at, const std::string& text,
                      const std::string& colour) {
  const Eigen::Vector2d c = toPage(at);
  body_ << "<text x=\"" << c.x() << "\" y=\"" << c.y()
        << "\" font-family=\"sans-serif\" font-size=\"11\" fill=\"" << xmlEscape(colour) << "\">"
        << xmlEscape(text) << "</text>\n";
}

std::string SvgCanvas::str() const {
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << columns_ * panel_ << "\" height=\""
     << rows_ * panel_ << "\" viewBox=\"0 0 " << columns_ * panel_ << " " << rows_ * panel_
     << "\">\n"
     << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
     << body_.str() << "</svg>\n";
  return os.str();
}

void SvgCanvas::save(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot write SVG file");
  out << str();
  if (!out) throw InputError(path + ": cannot write SVG file");
}

}  // namespace cgrasp::cli
