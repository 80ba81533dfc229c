#include "morph/planar_rotation.h"

#include <cmath>

#include "core/det_math.h"

namespace erl2d::morph {

namespace {

// radians -> the file's unit, canonically in (-pi, pi] so equal rotations print equally.
double from_radians(double rad, bool degrees) {
  if (rad > det::kPi) rad -= 2 * det::kPi;
  if (rad <= -det::kPi) rad += 2 * det::kPi;
  return degrees ? rad * (180.0 / det::kPi) : rad;
}

PlanarRotation failed(std::string message) {
  PlanarRotation r;
  r.error = std::move(message);
  return r;
}

constexpr const char* kAboutY = "; erl2d's robots lie in the x-z plane, so rotations must be about the y axis";

}  // namespace

PlanarRotation planar_rotation(std::string_view attribute, const std::vector<double>& v,
                               bool degrees) {
  PlanarRotation r;
  if (attribute == "quat") {  // MuJoCo order: w x y z
    const double w = v[0], x = v[1], y = v[2], z = v[3];
    if (w == 0 && x == 0 && y == 0 && z == 0) return failed("quat is all zero");
    if (x != 0 || z != 0) return failed(std::string("non-planar rotation quat") + kAboutY);
    if (y == 0) return r;
    // R(q) e_z for q = (w, 0, y, 0), without normalising q first: no trigonometry needed.
    const double n = w * w + y * y;
    r.identity = false;
    r.z_axis = {2 * w * y / n, (w * w - y * y) / n};
    r.angle = from_radians(2 * det::atan2(y, w), degrees);
    return r;
  }
  if (attribute == "axisangle") {  // x y z angle (angle in the file's unit)
    const double ax = v[0], ay = v[1], az = v[2], a = v[3];
    if (a == 0) return r;
    if (ax != 0 || az != 0) return failed(std::string("non-planar rotation axisangle") + kAboutY);
    if (ay == 0) return failed("axisangle has a zero axis");
    const double file_angle = ay > 0 ? a : -a;
    const double rad = degrees ? file_angle * (det::kPi / 180.0) : file_angle;
    double s = 0, c = 0;
    det::sincos(rad, &s, &c);
    r.identity = false;
    r.z_axis = {s, c};
    r.angle = file_angle;  // exactly as written: no unit round trip
    return r;
  }
  if (attribute == "euler") {
    if (v[0] == 0 && v[1] == 0 && v[2] == 0) return r;
    if (v[0] != 0 || v[2] != 0) return failed(std::string("non-planar rotation euler") + kAboutY);
    return failed("euler rotations are not supported: state the rotation about y as axisangle=\"0 1 0 angle\"");
  }
  if (attribute == "zaxis") {
    const double a = v[0], b = v[1], c = v[2];
    if (b != 0) return failed(std::string("non-planar rotation zaxis") + kAboutY);
    if (a == 0 && c == 0) return failed("zaxis is all zero");
    if (a == 0 && c > 0) return r;
    const double n = std::sqrt(a * a + c * c);  // sqrt is correctly rounded: deterministic
    r.identity = false;
    r.z_axis = {a / n, c / n};
    r.angle = from_radians(det::atan2(a, c), degrees);
    return r;
  }
  if (attribute == "xyaxes") {
    if (v[0] > 0 && v[1] == 0 && v[2] == 0 && v[4] > 0 && v[5] == 0) return r;
    return failed("xyaxes other than the identity are not supported: state the rotation about y as axisangle=\"0 1 0 angle\"");
  }
  return failed("unknown rotation attribute");
}

}  // namespace erl2d::morph
