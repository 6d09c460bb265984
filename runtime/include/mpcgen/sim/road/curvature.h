// Curvature from three consecutive points, thesis eq. 5.7.2:
//   rho = 2 sin(theta / 2) / sqrt(|v1| |v2|),  theta = angle between v1 = p1 - p0 and v2 = p2 - p1.
// Exact (1 / R) for equally spaced points on a circle of radius R.
#pragma once

namespace mpcgen::sim {

// Unsigned curvature [1/m]; 0 for collinear or coincident points.
double three_point_curvature(double x0, double y0, double x1, double y1, double x2, double y2);

// Same magnitude, positive when the points turn left.
double signed_three_point_curvature(double x0, double y0, double x1, double y1, double x2, double y2);

}  // namespace mpcgen::sim
