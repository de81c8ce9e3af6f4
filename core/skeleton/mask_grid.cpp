// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/mask_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace celfx::skeleton {

namespace {
// One empty cell around the shape: every boundary cell then has an outside
// 4-neighbour inside the grid, which contour tracing and the EDT rely on.
constexpr int kMargin = 1;
}  // namespace

Status mask_grid_from_image(MaskGrid& grid, ConstImageView mask, int channel, float threshold) {
  if (!mask.valid()) return Status::bad_input("mask_grid_from_image: the mask image is empty");
  if (channel < 0 || channel >= mask.nchannels())
    return Status::bad_param("mask_grid_from_image: channel " + std::to_string(channel) + " of a " +
                             std::to_string(mask.nchannels()) + "-channel mask");
  // The grid covers the inside pixels' bounding box only: a lock is small
  // beside the frame it is drawn in.
  const Roi full = mask.bounds();
  auto is_inside = [&](int x, int y) {
    const float v = mask.pixel(x, y)[channel];
    return std::isfinite(v) && v > threshold;
  };
  int x1 = full.x2, y1 = full.y2, x2 = full.x1, y2 = full.y1;
  for (int y = full.y1; y < full.y2; ++y)
    for (int x = full.x1; x < full.x2; ++x)
      if (is_inside(x, y)) {
        x1 = std::min(x1, x);
        y1 = std::min(y1, y);
        x2 = std::max(x2, x + 1);
        y2 = std::max(y2, y + 1);
      }
  if (x2 <= x1) x2 = x1 = full.x1, y2 = y1 = full.y1;  // nothing inside: an empty grid
  const Roi b(x1, y1, x2, y2);
  grid.x0 = b.x1 - kMargin;
  grid.y0 = b.y1 - kMargin;
  grid.width = b.width() + 2 * kMargin;
  grid.height = b.height() + 2 * kMargin;
  grid.inside.assign(size_t(grid.width) * size_t(grid.height), 0);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x)
      if (is_inside(x, y)) grid.inside[size_t(y - grid.y0) * size_t(grid.width) + size_t(x - grid.x0)] = 1;
  return Status::ok();
}

Status mask_grid_from_polygon(MaskGrid& grid, const Polyline& polygon) {
  if (polygon.size() < 3) return Status::bad_input("mask_grid_from_polygon: a polygon needs 3 or more points");
  double xmin = polygon[0].x(), xmax = xmin, ymin = polygon[0].y(), ymax = ymin;
  for (const Vec2& p : polygon) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
      return Status::bad_input("mask_grid_from_polygon: a polygon point is not finite");
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  grid.x0 = int(std::floor(xmin)) - kMargin;
  grid.y0 = int(std::floor(ymin)) - kMargin;
  grid.width = int(std::ceil(xmax)) - grid.x0 + kMargin + 1;
  grid.height = int(std::ceil(ymax)) - grid.y0 + kMargin + 1;
  grid.inside.assign(size_t(grid.width) * size_t(grid.height), 0);
  // Scanline even-odd fill at cell centres.
  const size_t n = polygon.size();
  std::vector<double> xs;
  for (int j = 0; j < grid.height; ++j) {
    const double yc = grid.y0 + j + 0.5;
    xs.clear();
    for (size_t k = 0; k < n; ++k) {
      const Vec2& a = polygon[k];
      const Vec2& b = polygon[(k + 1) % n];
      if ((a.y() <= yc) != (b.y() <= yc)) xs.push_back(a.x() + (yc - a.y()) / (b.y() - a.y()) * (b.x() - a.x()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre x0 + i + 0.5 lies in [xs[k], xs[k+1]).
      const int i1 = std::max(0, int(std::ceil(xs[k] - grid.x0 - 0.5)));
      const int i2 = std::min(grid.width, int(std::ceil(xs[k + 1] - grid.x0 - 0.5)));
      for (int i = i1; i < i2; ++i) grid.inside[size_t(j) * size_t(grid.width) + size_t(i)] = 1;
    }
  }
  return Status::ok();
}

Status outer_contour(Polyline& contour, std::vector<std::array<int, 2>>& contour_cells, MaskGrid& filled,
                     const MaskGrid& grid) {
  if (grid.width <= 0 || grid.height <= 0) return Status::bad_input("outer_contour: the grid is empty");
  cv::Mat m(grid.height, grid.width, CV_8UC1, const_cast<std::uint8_t*>(grid.inside.data()));
  cv::Mat work = m.clone();  // findContours may modify its input
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(work, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return Status::bad_input("outer_contour: the mask has no pixel inside");
  size_t best = 0;
  double best_area = -1;
  for (size_t k = 0; k < contours.size(); ++k) {
    // Area of the filled contour plus its length, so that one-cell-wide
    // shapes (area 0) still compare; ties keep the first found.
    const double a = std::abs(cv::contourArea(contours[k])) + double(contours[k].size());
    if (a > best_area) {
      best_area = a;
      best = k;
    }
  }
  filled = grid;
  cv::Mat f(grid.height, grid.width, CV_8UC1, cv::Scalar(0));
  cv::drawContours(f, contours, int(best), cv::Scalar(1), cv::FILLED, cv::LINE_8);
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i) filled.inside[size_t(j) * size_t(grid.width) + size_t(i)] = f.at<std::uint8_t>(j, i);
  contour.clear();
  contour_cells.clear();
  for (const cv::Point& p : contours[best]) {
    contour.push_back(grid.centre(p.x, p.y));
    contour_cells.push_back({p.x, p.y});
  }
  return Status::ok();
}

}  // namespace celfx::skeleton
