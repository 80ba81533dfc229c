#include "core/det_math.h"

#include <sleef.h>

namespace erl2d::det {

float sin(float x) { return Sleef_cinz_sinf1_u10purec(x); }
float cos(float x) { return Sleef_cinz_cosf1_u10purec(x); }
void sincos(float x, float* s, float* c) {
  const Sleef_float_2 r = Sleef_cinz_sincosf1_u10purec(x);
  *s = r.x;
  *c = r.y;
}
float atan2(float y, float x) { return Sleef_cinz_atan2f1_u10purec(y, x); }
float exp(float x) { return Sleef_cinz_expf1_u10purec(x); }
float log(float x) { return Sleef_cinz_logf1_u10purec(x); }
float tanh(float x) { return Sleef_cinz_tanhf1_u10purec(x); }

double sin(double x) { return Sleef_cinz_sind1_u10purec(x); }
double cos(double x) { return Sleef_cinz_cosd1_u10purec(x); }
void sincos(double x, double* s, double* c) {
  const Sleef_double_2 r = Sleef_cinz_sincosd1_u10purec(x);
  *s = r.x;
  *c = r.y;
}
double atan2(double y, double x) { return Sleef_cinz_atan2d1_u10purec(y, x); }
double exp(double x) { return Sleef_cinz_expd1_u10purec(x); }
double log(double x) { return Sleef_cinz_logd1_u10purec(x); }
double tanh(double x) { return Sleef_cinz_tanhd1_u10purec(x); }

}  // namespace erl2d::det
