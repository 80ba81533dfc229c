#include "python/serve.h"

#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#ifdef ERL2D_HAVE_SERVE
#include "serve/server.h"
#endif

namespace erl2d::python {
namespace py = pybind11;

namespace {

#ifdef ERL2D_HAVE_SERVE
// A started server; stop() (also on garbage collection) ends it with the GIL released, so that a
// page's request that is being answered finishes.
class PyServer {
 public:
  PyServer(const std::vector<std::string>& dirs, const std::vector<std::pair<std::string, std::string>>& labels,
           const std::string& host, int port, bool token) {
    serve::ServeOptions o;
    for (const std::string& d : dirs) o.folders.push_back({d, ""});
    for (const auto& [name, dir] : labels) o.folders.push_back({dir, name});
    o.host = host;
    o.port = port;
    o.token = token;
    server_ = std::make_unique<serve::Server>(o);
    server_->start();
  }
  ~PyServer() { stop(); }
  void stop() {
    std::unique_ptr<serve::Server> s = std::move(server_);  // under the GIL: one caller takes it
    if (!s) return;
    py::gil_scoped_release release;
    s->stop();
    s.reset();
  }
  std::string url() const { return server_ ? server_->url() : ""; }
  int port() const { return server_ ? server_->port() : 0; }
  std::string token() const { return server_ ? server_->token() : ""; }
  bool running() const { return server_ != nullptr; }

 private:
  std::unique_ptr<serve::Server> server_;
};
#endif

}  // namespace

void add_serve(py::module_& m) {
#ifdef ERL2D_HAVE_SERVE
  py::class_<PyServer>(m, "_Server")
      .def(py::init<const std::vector<std::string>&, const std::vector<std::pair<std::string, std::string>>&,
                    const std::string&, int, bool>(),
           py::arg("dirs"), py::arg("labels"), py::arg("host"), py::arg("port"), py::arg("token"))
      .def("stop", &PyServer::stop)
      .def_property_readonly("url", &PyServer::url)
      .def_property_readonly("port", &PyServer::port)
      .def_property_readonly("token", &PyServer::token)
      .def_property_readonly("running", &PyServer::running);
#else
  m.def("_Server", [](py::args, py::kwargs) -> py::none {
    throw InputError("erl2d.serve: this erl2d was built without serve (-DERL2D_SERVE=OFF; libcpp-httplib-dev)");
  });
#endif
}

}  // namespace erl2d::python
