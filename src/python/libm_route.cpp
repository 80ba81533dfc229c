#include "python/libm_route.h"

#include <elf.h>
#include <link.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/libm_interpose.h"

namespace erl2d::python {
namespace {

struct Route {
  const char* name;
  void* to;
  int patched = 0;
};

struct Search {
  std::vector<Route> routes;
  std::string library;  // the libbox2d.so found, empty if none
  std::string error;
};

// An address of the dynamic section: glibc has relocated it in memory for most tags, not always.
template <class T>
T* dyn_ptr(const dl_phdr_info* info, ElfW(Addr) p) {
  return reinterpret_cast<T*>(p < info->dlpi_addr ? p + info->dlpi_addr : p);
}

bool write_slot(void** slot, void* to, std::string& error) {
  const long page = sysconf(_SC_PAGESIZE);
  auto* start = reinterpret_cast<void*>(reinterpret_cast<std::uintptr_t>(slot) & ~static_cast<std::uintptr_t>(page - 1));
  // A lazily bound .got.plt is writable; with full RELRO it is read-only after loading.
  if (mprotect(start, static_cast<std::size_t>(page), PROT_READ | PROT_WRITE) != 0) {
    error = std::string("mprotect of a GOT page failed: ") + std::strerror(errno);
    return false;
  }
  *slot = to;
  return true;
}

int visit(dl_phdr_info* info, std::size_t, void* data) {
  auto* s = static_cast<Search*>(data);
  const char* name = info->dlpi_name;
  if (name == nullptr || std::strstr(name, "libbox2d.so") == nullptr) return 0;
  s->library = name;
  const ElfW(Dyn)* dyn = nullptr;
  for (int i = 0; i < info->dlpi_phnum; ++i)
    if (info->dlpi_phdr[i].p_type == PT_DYNAMIC)
      dyn = reinterpret_cast<const ElfW(Dyn)*>(info->dlpi_addr + info->dlpi_phdr[i].p_vaddr);
  if (dyn == nullptr) {
    s->error = "no dynamic section";
    return 1;
  }
  const ElfW(Sym)* symtab = nullptr;
  const char* strtab = nullptr;
  const ElfW(Rela)* jmprel = nullptr;
  std::size_t jmprel_size = 0;
  const ElfW(Rela)* rela = nullptr;
  std::size_t rela_size = 0;
  for (const ElfW(Dyn)* d = dyn; d->d_tag != DT_NULL; ++d) {
    switch (d->d_tag) {
      case DT_SYMTAB: symtab = dyn_ptr<const ElfW(Sym)>(info, d->d_un.d_ptr); break;
      case DT_STRTAB: strtab = dyn_ptr<const char>(info, d->d_un.d_ptr); break;
      case DT_JMPREL: jmprel = dyn_ptr<const ElfW(Rela)>(info, d->d_un.d_ptr); break;
      case DT_PLTRELSZ: jmprel_size = d->d_un.d_val; break;
      case DT_RELA: rela = dyn_ptr<const ElfW(Rela)>(info, d->d_un.d_ptr); break;
      case DT_RELASZ: rela_size = d->d_un.d_val; break;
      default: break;
    }
  }
  if (symtab == nullptr || strtab == nullptr) {
    s->error = "no symbol or string table";
    return 1;
  }
  // Calls through the PLT (JUMP_SLOT) and address loads (GLOB_DAT) alike.
  const auto patch = [&](const ElfW(Rela)* r, std::size_t bytes) {
    for (std::size_t i = 0; r != nullptr && i < bytes / sizeof(ElfW(Rela)); ++i) {
      const auto type = ELF64_R_TYPE(r[i].r_info);
      if (type != R_X86_64_JUMP_SLOT && type != R_X86_64_GLOB_DAT) continue;
      const char* sym = strtab + symtab[ELF64_R_SYM(r[i].r_info)].st_name;
      for (Route& route : s->routes) {
        if (std::strcmp(sym, route.name) != 0) continue;
        if (!write_slot(reinterpret_cast<void**>(info->dlpi_addr + r[i].r_offset), route.to, s->error)) return false;
        ++route.patched;
      }
    }
    return true;
  };
  if (!patch(jmprel, jmprel_size) || !patch(rela, rela_size)) return 1;
  return 1;  // the first libbox2d.so is the one this module links
}

}  // namespace

void route_box2d_libm_imports() {
  det::ensure_libm_interposed();
  // The interposer's definitions (core/libm_interpose.cpp, in this module; -Bsymbolic-functions
  // makes these addresses its own, not libm's).
  Search s;
  s.routes = {{"sinf", reinterpret_cast<void*>(static_cast<float (*)(float)>(&::sinf))},
              {"cosf", reinterpret_cast<void*>(static_cast<float (*)(float)>(&::cosf))},
              {"sincosf", reinterpret_cast<void*>(static_cast<void (*)(float, float*, float*)>(&::sincosf))},
              {"atan2f", reinterpret_cast<void*>(static_cast<float (*)(float, float)>(&::atan2f))},
              {"expf", reinterpret_cast<void*>(static_cast<float (*)(float)>(&::expf))}};
  dl_iterate_phdr(visit, &s);
  if (s.library.empty()) throw RuntimeError("erl2d: libbox2d.so is not loaded; cannot route its libm imports");
  if (!s.error.empty()) throw RuntimeError("erl2d: " + s.library + ": " + s.error);
  for (const Route& r : s.routes)
    if (r.patched == 0)
      throw RuntimeError("erl2d: " + s.library + " imports no " + r.name +
                         "; this Box2D build differs from Debian's 2.4.1 (core/libm_interpose.h)");
}

}  // namespace erl2d::python
