#include "python/course.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/rng.h"
#include "evo/individual.h"
#include "evo/registry.h"
#include "evo/selection.h"
#include "course/grade.h"

namespace py = pybind11;

namespace erl2d::python {
namespace {

// What a survivors function sees of an individual: a copy, read-only.
struct IndividualView {
  std::uint64_t id = 0;
  int age = 0;
  double fitness = 0;  // NaN: a failed evaluation
};

// The generation's selection stream, lent to one call of the function: below(n) is Stream::below,
// the very draws a C++ selection makes. Unusable once the call has returned.
struct StreamView {
  Stream* stream = nullptr;

  std::uint64_t below(long long n) {
    if (stream == nullptr)
      throw RuntimeError("rng.below: this rng was lent to one survivors(pop, rng) call, which has returned; "
                         "draw only inside the call");
    if (n < 1) throw InputError(fmt::format("rng.below({}): n must be at least 1 (a uniform integer in [0, n))", n));
    return stream->below(static_cast<std::uint64_t>(n));
  }
};

// The Python function and what it last raised. Its Python objects are released with the GIL held.
struct Callable {
  py::object fn;
  std::string label;  // "survivors() (tournament.py:20)": how errors name the function
  py::object error;   // the exception it last raised in a run, or None
};

std::shared_ptr<Callable> make_callable(py::object fn, std::string label) {
  auto* c = new Callable{std::move(fn), std::move(label), py::none()};
  return std::shared_ptr<Callable>(c, [](Callable* p) {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      delete p;
    } else {  // the interpreter is gone: nothing to give the objects back to
      p->fn.release();
      p->error.release();
      delete p;
    }
  });
}

std::string shortened(std::string s) {
  constexpr std::size_t kMax = 160;
  if (s.size() > kMax) s = s.substr(0, kMax) + "...";
  return s;
}

// "raised ZeroDivisionError: division by zero, at tournament.py line 25"
std::string raised_words(py::error_already_set& e) {
  std::string type = "an exception";
  std::string text;
  std::string where;
  try {
    type = py::str(e.type().attr("__name__"));
    text = py::str(e.value());
    if (e.trace()) {
      const py::list frames = py::module_::import("traceback").attr("extract_tb")(e.trace());
      if (!frames.empty()) {
        const py::object last = frames[frames.size() - 1];
        where = fmt::format(", at {} line {}", py::str(last.attr("filename")).cast<std::string>(),
                            last.attr("lineno").cast<long>());
      }
    }
  } catch (py::error_already_set&) {  // a broken __str__: the type is enough
  }
  return fmt::format("raised {}{}{}", type, text.empty() ? "" : ": " + text, where);
}

// A Python function as the selection registered as `name`. Strict (erl2d.run): a bad return is
// an error naming the function. Not strict (the rules' grading): any list of indices is returned,
// for the grader to score (unsorted output is the "sorted" rule's business, not an error).
class PythonSelection final : public evo::Selection {
 public:
  PythonSelection(std::string name, std::shared_ptr<Callable> callable, bool strict)
      : name_(std::move(name)), c_(std::move(callable)), strict_(strict) {}

  std::string_view name() const override { return name_; }

  std::vector<std::size_t> survivors(std::span<const evo::Individual> pop, Stream& rng) const override {
    py::gil_scoped_acquire gil;  // erl2d.run calls this from a trial thread, the GIL released
    std::vector<std::size_t> out;
    std::string bad;  // set when the return value is unusable
    {
      py::list individuals;
      for (const evo::Individual& i : pop) individuals.append(py::cast(IndividualView{i.id, i.age, i.fitness}));
      py::object lent = py::cast(StreamView{&rng});
      struct Recall {
        StreamView& v;
        ~Recall() { v.stream = nullptr; }
      } recall{lent.cast<StreamView&>()};
      py::object ret;
      try {
        ret = c_->fn(individuals, lent);
      } catch (py::error_already_set& e) {
        if (strict_) c_->error = e.value();
        throw RuntimeError(fmt::format("selection '{}': {} {}", name_, c_->label, raised_words(e)));
      }
      try {
        if (py::isinstance<py::str>(ret) || py::isinstance<py::bytes>(ret) || !py::hasattr(ret, "__iter__")) {
          bad = "return a list of ints, the survivors' indices into pop";
        } else {
          for (py::handle h : ret) {
            if (PyBool_Check(h.ptr()) || !PyIndex_Check(h.ptr())) {
              bad = fmt::format("it holds {} (a {}); the survivors are ints, indices into pop",
                                shortened(py::repr(h)), py::str(py::type::handle_of(h).attr("__name__")).cast<std::string>());
              break;
            }
            const long long v = py::int_(py::reinterpret_borrow<py::object>(h)).cast<long long>();
            if (v < 0) {
              bad = fmt::format("it holds {}; the survivors are indices into pop, 0 to {}", v, pop.size() - 1);
              break;
            }
            out.push_back(static_cast<std::size_t>(v));
          }
        }
      } catch (py::error_already_set& e) {
        bad = raised_words(e) + " while its return value was read";
      } catch (py::cast_error&) {
        bad = "it holds an index too large for an index into pop";
      }
      if (bad.empty() && strict_) {
        if (out.empty() && !pop.empty())
          bad = "at least one survivor is needed (the new mutants' parents are drawn from the survivors)";
        for (std::size_t k = 0; bad.empty() && k < out.size(); ++k)
          if (out[k] >= pop.size() || (k > 0 && out[k] <= out[k - 1]))
            bad = fmt::format("the survivors must be ascending indices into the population of {} (each in 0..{}, "
                              "sorted, no repeats)",
                              pop.size(), pop.size() - 1);
      }
      if (!bad.empty())
        bad = fmt::format("selection '{}': {} returned {}: {}", name_, c_->label, shortened(py::repr(ret)), bad);
    }
    if (!bad.empty()) throw RuntimeError(bad);
    return out;
  }

 private:
  std::string name_;
  std::shared_ptr<Callable> c_;
  bool strict_;
};

// erl2d.run's selection_override: while open, the registered selection `name` is the function.
class Override {
 public:
  Override(const std::string& name, py::object fn, std::string label)
      : c_(make_callable(std::move(fn), label)) {
    auto c = c_;
    o_ = std::make_unique<evo::SelectionOverride>(
        name, [name, c] { return std::make_unique<PythonSelection>(name, c, true); },
        fmt::format("the Python function {}", label));
  }
  void close() { o_.reset(); }
  py::object error() const { return c_->error; }

 private:
  std::shared_ptr<Callable> c_;
  std::unique_ptr<evo::SelectionOverride> o_;
};

}  // namespace

void add_course(py::module_& m) {
  py::class_<IndividualView>(m, "Individual", "What a survivors(pop, rng) function sees of an individual (a copy).")
      .def_readonly("id", &IndividualView::id, "unique within a trial, in creation order")
      .def_readonly("age", &IndividualView::age, "generations survived (0 for a new individual)")
      .def_readonly("fitness", &IndividualView::fitness, "final torso x, m; NaN for a failed evaluation")
      .def("__repr__", [](const IndividualView& i) {
        return fmt::format("erl2d.Individual(id={}, age={}, fitness={})", i.id, i.age,
                           py::repr(py::float_(i.fitness)).cast<std::string>());
      });
  py::class_<StreamView>(m, "SelectionStream",
                         "The generation's selection stream, lent to one survivors(pop, rng) call: rng.below(n).")
      .def("below", &StreamView::below, py::arg("n"),
           "A uniform integer in [0, n) (n >= 1): the stream's next draw, Stream::below of the C++ operators.");
  py::class_<Override>(m, "_SelectionOverride")
      .def(py::init<const std::string&, py::object, std::string>(), py::arg("name"), py::arg("fn"), py::arg("label"))
      .def("close", &Override::close)
      .def_property_readonly("error", &Override::error);
  m.def(
      "_grade_course",
      [](py::object fn, std::string label, const std::string& rules, const std::string& trial_dir,
         const std::string& golden_path, int generations, const std::string& handout) {
        const PythonSelection selection("tournament", make_callable(std::move(fn), std::move(label)), false);
        const course::CourseScore s =
            course::grade_course(selection, rules, trial_dir, golden_path, generations, handout);
        return py::make_tuple(s.report, s.earned, s.points, s.lost);
      },
      py::arg("fn"), py::arg("label"), py::arg("rules"), py::arg("trial_dir"), py::arg("golden"), py::arg("generations"),
      py::arg("handout") = "");
}

}  // namespace erl2d::python
