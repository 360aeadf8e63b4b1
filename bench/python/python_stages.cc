#include "bench/python/python_stages.h"

#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "frontends/search/search_registry.h"
#include "timealloc/time_allocator_registry.h"

namespace py = pybind11;

namespace trajlab::python {
namespace {

// A Python object owned from C++ threads that may not hold the GIL: copies share it, and
// the last one takes the GIL to release the reference.
using SharedPyObject = std::shared_ptr<py::object>;

SharedPyObject Share(py::object object) {
  return SharedPyObject(new py::object(std::move(object)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
}

// Reads the keys the class declares in `options` through `reader` and builds an instance.
SharedPyObject Instantiate(const SharedPyObject& cls, ConfigReader& reader) {
  py::gil_scoped_acquire gil;
  py::dict keywords;
  if (py::hasattr(*cls, "options")) {
    const py::dict declared = cls->attr("options");
    for (const auto& [key, value] : declared) {
      const std::string name = key.cast<std::string>();
      if (py::isinstance<py::bool_>(value)) {
        keywords[key] = reader.Bool(name, value.cast<bool>(), "(Python option)");
      } else if (py::isinstance<py::int_>(value)) {
        keywords[key] = reader.Integer(name, value.cast<int>(), std::numeric_limits<int>::min(),
                                       std::numeric_limits<int>::max(), "(Python option)");
      } else {
        keywords[key] = reader.Number(name, value.cast<double>(), NumberRange::Any(), "",
                                      "(Python option)");
      }
    }
  }
  return Share((*cls)(**keywords));
}

std::string PythonError(const std::string& what, py::error_already_set& error) {
  return what + " raised " + error.what();
}

class PythonTimeAllocator final : public TimeAllocatorWithOptions<TimeAllocatorOptions> {
 public:
  PythonTimeAllocator(std::string name, SharedPyObject instance)
      : name_(std::move(name)), instance_(std::move(instance)) {}
  std::string name() const override { return name_; }

 protected:
  void DoAllocate(const Eigen::Ref<const Eigen::MatrixXd>& waypoints,
                  const std::vector<double>& segment_lengths, const KinematicLimits& limits,
                  AllocationResult* result) const override {
    py::gil_scoped_acquire gil;
    try {
      py::dict limit_dict;
      limit_dict["v_max"] = limits.v_max;
      limit_dict["a_max"] = limits.a_max;
      limit_dict["j_max"] = limits.j_max;
      const Eigen::MatrixXd rows = waypoints.transpose();
      const py::object durations =
          instance_->attr("allocate")(rows, py::cast(segment_lengths), limit_dict);
      result->durations = durations.cast<std::vector<double>>();
    } catch (py::error_already_set& error) {
      result->status = Status::kSolverError;
      result->message = PythonError(name_ + ".allocate", error);
    } catch (const py::cast_error&) {
      result->status = Status::kSolverError;
      result->message = name_ + ".allocate must return a sequence of numbers";
    }
  }

 private:
  std::string name_;
  SharedPyObject instance_;
};

class PythonPathSearch final : public PathSearch {
 public:
  PythonPathSearch(std::string name, SharedPyObject instance)
      : name_(std::move(name)), instance_(std::move(instance)) {}
  std::string name() const override { return name_; }

 protected:
  // A Python search is not interrupted: Search() checks the deadline before it starts.
  SearchResult DoSearch(const GridMap& map, Cell start, Cell goal,
                        const Deadline& /*deadline*/) const override {
    SearchResult result;
    py::gil_scoped_acquire gil;
    try {
      // A read-only view of the map's cells, valid for this call only (no copy).
      py::array_t<std::uint8_t> occupancy(
          {map.height(), map.width()}, reinterpret_cast<const std::uint8_t*>(map.cells().data()),
          py::none());
      py::detail::array_proxy(occupancy.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
      const py::object cells = instance_->attr("search")(occupancy, py::make_tuple(start.x, start.y),
                                                         py::make_tuple(goal.x, goal.y));
      if (cells.is_none()) {
        result.status = Status::kInfeasible;
        result.message = name_ + ".search found no path";
        return result;
      }
      for (const auto& [x, y] : cells.cast<std::vector<std::pair<int, int>>>()) {
        result.cells.push_back({x, y});
      }
      result.status = Status::kSuccess;
    } catch (py::error_already_set& error) {
      result.status = Status::kSolverError;
      result.message = PythonError(name_ + ".search", error);
    } catch (const py::cast_error&) {
      result.status = Status::kSolverError;
      result.message = name_ + ".search must return a sequence of (x, y) cells or None";
    }
    return result;
  }

 private:
  std::string name_;
  SharedPyObject instance_;
};

// The names this module added, removed again at interpreter exit (before the registries'
// Python references would outlive the interpreter).
std::set<std::string>& AddedAllocators() {
  static std::set<std::string> names;
  return names;
}
std::set<std::string>& AddedSearches() {
  static std::set<std::string> names;
  return names;
}

std::string Description(const py::object& cls, const std::string& description) {
  if (!description.empty()) return description;
  return "Python class " + py::str(cls.attr("__qualname__")).cast<std::string>();
}

void RegisterTimeAllocator(const std::string& name, const py::object& cls,
                           const std::string& description) {
  const SharedPyObject shared = Share(cls);
  TimeAllocatorRegistry().Add(
      {name, Description(cls, description),
       [name, shared](ConfigReader& r) -> std::unique_ptr<TimeAllocator> {
         return std::make_unique<PythonTimeAllocator>(name, Instantiate(shared, r));
       }});
  AddedAllocators().insert(name);
}

void RegisterPathSearch(const std::string& name, const py::object& cls,
                        const std::string& description) {
  const SharedPyObject shared = Share(cls);
  PathSearchRegistry().Add({name, Description(cls, description),
                            [name, shared](ConfigReader& r) -> std::unique_ptr<PathSearch> {
                              return std::make_unique<PythonPathSearch>(name,
                                                                        Instantiate(shared, r));
                            }});
  AddedSearches().insert(name);
}

template <typename Interface>
bool Unregister(Registry<Interface>& registry, std::set<std::string>& added,
                const std::string& name) {
  if (added.erase(name) == 0) {
    throw std::invalid_argument("'" + name + "' is not a " + registry.kind() +
                                " registered from Python");
  }
  return registry.Remove(name);
}

void UnregisterAll() {
  for (const std::string& name : AddedAllocators()) TimeAllocatorRegistry().Remove(name);
  for (const std::string& name : AddedSearches()) PathSearchRegistry().Remove(name);
  AddedAllocators().clear();
  AddedSearches().clear();
}

}  // namespace

void BindPythonStages(py::module_& m) {
  m.def("register_time_allocator", &RegisterTimeAllocator, py::arg("name"), py::arg("cls"),
        py::arg("description") = "",
        "Register a Python class as time allocator `name` (see docs/python.md).");
  m.def("register_path_search", &RegisterPathSearch, py::arg("name"), py::arg("cls"),
        py::arg("description") = "",
        "Register a Python class as path search `name` (see docs/python.md).");
  m.def("unregister_time_allocator", [](const std::string& name) {
    return Unregister(TimeAllocatorRegistry(), AddedAllocators(), name);
  });
  m.def("unregister_path_search", [](const std::string& name) {
    return Unregister(PathSearchRegistry(), AddedSearches(), name);
  });
  m.def("time_allocator_types", [] { return TimeAllocatorRegistry().Names(); });
  m.def("path_search_types", [] { return PathSearchRegistry().Names(); });
  py::module_::import("atexit").attr("register")(py::cpp_function(&UnregisterAll));
}

}  // namespace trajlab::python
