#pragma once
// Box2D's libm imports inside the Python module. An executable takes Debian's libbox2d.so
// imports of sinf, cosf, sincosf, atan2f and expf with its own definitions (core/libm_interpose.h),
// but a module that python3 dlopens cannot: python3 itself loaded libm first, and the dynamic
// linker binds libbox2d.so's imports to the first definition in load order. So at import the
// module points libbox2d.so's GOT entries for those five names at the same SLEEF definitions the
// executable gets (the interposer's objects, linked into the module; -Bsymbolic-functions binds
// the module's own references to them).
#include <string>

namespace erl2d::python {

// Routes the imports (idempotent). Throws RuntimeError naming what failed: libbox2d.so not
// loaded, an import not found, or a GOT page that cannot be written. Then
// det::routed_libm_calls() counts Box2D's calls, as in the executable.
void route_box2d_libm_imports();

}  // namespace erl2d::python
