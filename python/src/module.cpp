/// pericontact._core: the library's studies for Python. Cases cross as their tables (dicts of
/// the TOML tables); results come back as the JSON and files the command line writes, and the
/// grid fields as NumPy arrays. The Python package (python/pericontact/) wraps this module with
/// the documented classes; nothing here computes physics.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "pericontact/error.hpp"
#include "pericontact/io/case_design.hpp"
#include "pericontact/io/case_reader.hpp"
#include "pericontact/io/writers.hpp"
#include "pericontact/resources.hpp"
#include "pericontact/study/compare.hpp"
#include "pericontact/study/solve.hpp"
#include "pericontact/study/stress_report.hpp"
#include "pericontact/study/sweep.hpp"
#include "pericontact/version.hpp"

namespace py = pybind11;
namespace pc = pericontact;

namespace {

// ---------------------------------------------------------------------------------------------
// JSON <-> Python

template <class Json>
py::object to_python(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case Json::value_t::number_float:
      return py::float_(j.template get<double>());
    case Json::value_t::string:
      return py::str(j.template get<std::string>());
    case Json::value_t::array: {
      py::list out;
      for (const auto& element : j) out.append(to_python(element));
      return out;
    }
    case Json::value_t::object: {
      py::dict out;
      for (const auto& [key, value] : j.items()) out[py::str(key)] = to_python(value);
      return out;
    }
    default:
      return py::none();
  }
}

/// A Python string as UTF-8; one that has no UTF-8 form (a lone surrogate such as '\udcff',
/// from bytes decoded with errors="surrogateescape") is an InputError naming `where`.
std::string utf8(py::handle text, const std::string& where) {
  Py_ssize_t size = 0;
  const char* data = PyUnicode_AsUTF8AndSize(text.ptr(), &size);
  if (data == nullptr) {
    PyErr_Clear();
    throw pc::InputError(where.empty() ? "case" : where, py::repr(text).cast<std::string>(),
                         "must be text that UTF-8 can encode (it holds a lone surrogate, as "
                         "bytes decoded with errors=\"surrogateescape\" do)");
  }
  return std::string(data, static_cast<std::size_t>(size));
}

/// A Python value as case tables; `where` names it in errors (InputError, so the key is named).
pc::CaseTables to_tables(py::handle value, const std::string& where, int depth = 0) {
  constexpr int kMaxDepth = 32;  // a case is a few tables deep; more is a cycle or a mistake
  if (depth > kMaxDepth)
    throw pc::InputError(where, "(nested " + std::to_string(depth) + " deep)",
                         "at most " + std::to_string(kMaxDepth) +
                             " levels of lists and dicts (a list that holds itself?)");
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    try {
      return value.cast<std::int64_t>();
    } catch (const py::cast_error&) {
      throw pc::InputError(where, py::str(value).cast<std::string>(),
                           "an integer between -2^63 and 2^63");
    }
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return utf8(value, where);
  if (py::isinstance<py::dict>(value)) {
    pc::CaseTables out = pc::CaseTables::object();
    for (const auto& [key, element] : value.cast<py::dict>()) {
      const std::string name = utf8(py::str(key), where.empty() ? "case" : where);
      out[name] = to_tables(element, where.empty() ? name : where + "." + name, depth + 1);
    }
    return out;
  }
  // NumPy arrays and scalars: their Python equivalents.
  if (py::hasattr(value, "tolist") && !py::isinstance<py::list>(value))
    return to_tables(value.attr("tolist")(), where, depth + 1);
  if (py::hasattr(value, "__fspath__"))
    return to_tables(value.attr("__fspath__")(), where, depth + 1);
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    pc::CaseTables out = pc::CaseTables::array();
    std::size_t k = 0;
    for (const auto element : value) {
      out.push_back(to_tables(element, where + "[" + std::to_string(++k) + "]", depth + 1));
    }
    return out;
  }
  throw pc::InputError(where, py::repr(value).cast<std::string>(),
                       "must be a number, a string, a bool, a list or a dict, not " +
                           py::str(value.get_type().attr("__name__")).cast<std::string>());
}

// ---------------------------------------------------------------------------------------------
// Progress: the Python callback with the GIL held; Ctrl-C between steps stops a solve.

/// The callback, owned so that copies of the std::function never touch Python's reference
/// counts without the GIL.
pc::Progress make_progress(const py::object& callback) {
  auto held = std::shared_ptr<py::object>(new py::object(callback), [](py::object* o) {
    py::gil_scoped_acquire gil;
    delete o;
  });
  return [held](const std::string& message) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!held->is_none()) (*held)(message);
  };
}

// ---------------------------------------------------------------------------------------------
// Handles: a read case, and the results of the studies with the case they came from.

struct CaseHandle {
  std::shared_ptr<const pc::Case> input;
};

CaseHandle read_case(const py::dict& tables, const std::string& base_dir,
                     const std::string& source) {
  return CaseHandle{
      std::make_shared<const pc::Case>(pc::read_case(to_tables(tables, ""), base_dir, source))};
}

py::list files_list(const std::vector<pc::OutputFile>& files) {
  py::list out;
  for (const pc::OutputFile& file : files)
    out.append(py::make_tuple(file.name, py::bytes(file.bytes())));
  return out;
}

py::array_t<double> grid_array(const std::vector<double>& values, int nx, int ny) {
  py::array_t<double> out({static_cast<py::ssize_t>(nx), static_cast<py::ssize_t>(ny)});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

struct SolutionHandle {
  std::shared_ptr<const pc::Case> input;
  pc::Solution solution;

  py::object summary() const { return to_python(pc::summary_json(*input, solution)); }
  py::list files() const { return files_list(pc::solution_files(*input, solution)); }

  /// The FFT method's grid fields, (nx, ny) each, with the pixel centres.
  py::dict fields() const {
    py::dict out;
    if (!solution.fft) return out;
    const pc::FftSolution& f = solution.fft->field;
    const pc::PeriodicGrid& g = f.grid;
    out["pressure"] = grid_array(f.pressure, g.nx, g.ny);
    out["gap"] = grid_array(f.gap, g.nx, g.ny);
    out["displacement"] = grid_array(f.displacement, g.nx, g.ny);
    out["height"] = grid_array(pc::topography(*solution.fft->surface), g.nx, g.ny);
    py::array_t<double> x(g.nx), y(g.ny);
    for (int i = 0; i < g.nx; ++i) x.mutable_at(i) = g.x(i);
    for (int j = 0; j < g.ny; ++j) y.mutable_at(j) = g.y(j);
    out["x"] = x;
    out["y"] = y;
    return out;
  }

  /// The localization method's spot pressure of `level` (0-based) on a polar grid about its
  /// centre: r (radii), theta (angles), pressure (radii x angles). Empty out of contact.
  py::dict polar(std::size_t level, int radii, int angles) const {
    py::dict out;
    double a = 0.0;
    std::function<double(double, double)> p;
    if (solution.localization) {
      if (level != 0) throw pc::InputError("level", std::to_string(level + 1), "one level: 1");
      a = solution.localization->contact_radius;
      p = [this](double r, double t) { return solution.localization->pressure(r, t); };
    } else if (solution.multi_level) {
      const auto& levels = solution.multi_level->levels;
      if (level >= levels.size())
        throw pc::InputError("level", std::to_string(level + 1),
                             "levels 1 ... " + std::to_string(levels.size()));
      const pc::LevelSolution& l = levels[level];
      a = l.in_contact ? l.contact_radius : 0.0;
      p = [&l](double r, double t) { return l.pressure(r, t); };
    } else {
      return out;
    }
    radii = std::max(radii, 2);
    angles = std::max(angles, 1);
    py::array_t<double> r(radii), theta(angles);
    py::array_t<double> pressure(
        {static_cast<py::ssize_t>(radii), static_cast<py::ssize_t>(angles)});
    for (int i = 0; i < radii; ++i) r.mutable_at(i) = a * i / (radii - 1.0);
    for (int j = 0; j < angles; ++j) theta.mutable_at(j) = 2.0 * std::numbers::pi * j / angles;
    for (int i = 0; i < radii; ++i)
      for (int j = 0; j < angles; ++j)
        pressure.mutable_at(i, j) = a > 0.0 ? p(r.at(i), theta.at(j)) : 0.0;
    out["r"] = r;
    out["theta"] = theta;
    out["pressure"] = pressure;
    return out;
  }
};

struct SweepHandle {
  std::shared_ptr<const pc::Case> input;
  pc::Sweep sweep;

  py::dict columns() const {
    const pc::CurveTable table = pc::curve_table(sweep);
    py::dict out;
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      py::array_t<double> column(static_cast<py::ssize_t>(table.rows.size()));
      for (std::size_t r = 0; r < table.rows.size(); ++r) column.mutable_at(r) = table.rows[r][c];
      out[py::str(table.columns[c])] = column;
    }
    out["status"] = table.status;
    if (table.both) out["fft_status"] = table.fft_status;
    return out;
  }
  py::list files() const { return files_list(pc::sweep_files(*input, sweep)); }
};

struct CompareHandle {
  std::shared_ptr<const pc::Case> input;
  pc::Comparison comparison;
  py::object json() const { return to_python(pc::comparison_json(*input, comparison)); }
  py::list files() const { return files_list(pc::comparison_files(*input, comparison)); }
};

struct StressHandle {
  std::shared_ptr<const pc::Case> input;
  pc::StressReport report;
  py::list files() const { return files_list(pc::stress_files(*input, report)); }
};

/// The case's load, or an InputError naming [load] for a study that needs it.
const pc::LoadSpec& case_load(const pc::Case& input, const std::string& study) {
  if (!input.load)
    throw pc::InputError(
        "load", "(missing)",
        study + " needs a [load] table with one of " + pc::join(pc::load_quantity_names()));
  return input.load->spec;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "pericontact's C++ core (use the package `pericontact`, not this module)";
  m.attr("version") = pc::version;

  // Exceptions: InputError is a ValueError with .key, .value, .allowed; ModelLimitError a
  // RuntimeError with .largest (the largest value of each load quantity the model carries).
  static py::exception<pc::InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<pc::ModelLimitError> model_limit_error(m, "ModelLimitError",
                                                              PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const pc::InputError& raw) {
      const pc::InputError e = pc::in_case_terms(raw);
      py::object error = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      error.attr("key") = e.key();
      error.attr("value") = e.value();
      error.attr("allowed") = e.allowed();
      PyErr_SetObject(input_error.ptr(), error.ptr());
    } catch (const pc::ModelLimitError& e) {
      py::object error = py::reinterpret_borrow<py::object>(model_limit_error.ptr())(e.what());
      py::dict largest;
      for (const std::string& q : pc::load_quantity_names())
        if (std::isfinite(e.largest(q))) largest[py::str(q)] = e.largest(q);
      error.attr("largest") = largest;
      PyErr_SetObject(model_limit_error.ptr(), error.ptr());
    }
  });

  m.def(
      "read_tables", [](const std::string& path) { return to_python(pc::read_case_tables(path)); },
      py::arg("path"));
  m.def(
      "parse_tables",
      [](const std::string& text, const std::string& source) {
        return to_python(pc::parse_case_tables(text, source));
      },
      py::arg("text"), py::arg("source") = "<string>");
  m.def(
      "parse_value", [](const std::string& text) { return to_python(pc::parse_case_value(text)); },
      py::arg("text"));
  m.def("case_folder", &pc::case_folder, py::arg("path"));
  m.def("set_memory_limit", &pc::set_memory_limit, py::arg("bytes"));
  m.def("memory_limit", &pc::memory_limit);
  m.def(
      "set_key",
      [](const py::dict& tables, const py::str& key_text, const py::object& value) {
        const std::string key = utf8(key_text, "(the key)");
        pc::CaseTables t = to_tables(tables, "");
        pc::set_case_key(t, key, to_tables(value, key));
        return to_python(t);
      },
      py::arg("tables"), py::arg("key"), py::arg("value"));

  py::class_<CaseHandle>(m, "CaseHandle")
      .def(py::init(&read_case), py::arg("tables"), py::arg("base_dir"), py::arg("source"))
      .def_property_readonly("resolved",
                             [](const CaseHandle& c) { return to_python(c.input->resolved); })
      .def_property_readonly("levels",
                             [](const CaseHandle& c) {
                               return c.input->problem.has_indenters()
                                          ? c.input->problem.basis.size()
                                          : std::size_t{0};
                             })
      .def_property_readonly("has_load",
                             [](const CaseHandle& c) { return c.input->load.has_value(); })
      .def_property_readonly("has_sweep",
                             [](const CaseHandle& c) { return c.input->sweep.has_value(); })
      .def_property_readonly(
          "method", [](const CaseHandle& c) { return pc::to_string(c.input->solver.method); })
      .def_property_readonly("sweep_quantity",
                             [](const CaseHandle& c) -> py::object {
                               if (!c.input->sweep) return py::none();
                               return py::str(pc::to_string(c.input->sweep->quantity));
                             })
      .def_property_readonly("sweep_values", [](const CaseHandle& c) {
        return c.input->sweep ? c.input->sweep->values : std::vector<double>{};
      });

  py::class_<SolutionHandle>(m, "SolutionHandle")
      .def("summary", &SolutionHandle::summary)
      .def("files", &SolutionHandle::files)
      .def("fields", &SolutionHandle::fields)
      .def("polar", &SolutionHandle::polar, py::arg("level"), py::arg("radii"), py::arg("angles"))
      .def_property_readonly("converged",
                             [](const SolutionHandle& s) { return s.solution.converged(); })
      .def_property_readonly(
          "method", [](const SolutionHandle& s) { return pc::to_string(s.solution.method); })
      .def_property_readonly("message", [](const SolutionHandle& s) { return s.solution.message; });

  py::class_<SweepHandle>(m, "SweepHandle")
      .def("columns", &SweepHandle::columns)
      .def("files", &SweepHandle::files)
      .def_property_readonly("beyond_model",
                             [](const SweepHandle& s) { return s.sweep.beyond_model(); })
      .def_property_readonly("not_converged",
                             [](const SweepHandle& s) { return s.sweep.not_converged(); })
      .def_property_readonly("largest_value",
                             [](const SweepHandle& s) { return s.sweep.largest_value; });

  py::class_<CompareHandle>(m, "CompareHandle")
      .def("json", &CompareHandle::json)
      .def("files", &CompareHandle::files)
      .def("fft",
           [](const CompareHandle& c) {
             return SolutionHandle{c.input, c.comparison.fft};
           })
      .def("localization", [](const CompareHandle& c) -> py::object {
        if (!c.comparison.localization) return py::none();
        return py::cast(SolutionHandle{c.input, *c.comparison.localization});
      });

  py::class_<StressHandle>(m, "StressHandle")
      .def("files", &StressHandle::files)
      .def("solution", [](const StressHandle& s) {
        return SolutionHandle{s.input, s.report.solution};
      });

  // The studies: each releases the GIL while it computes (the progress callback takes it back).
  m.def(
      "solve",
      [](const CaseHandle& c, const py::object& progress) {
        const pc::Case& input = *c.input;
        const pc::LoadSpec& load = case_load(input, "solve");
        if (input.solver.method == pc::Method::both)
          throw pc::InputError("solver.method", "\"both\"",
                               "solve runs one method: \"localization\" or \"fft\"; compare() "
                               "runs both");
        pc::Progress report = make_progress(progress);
        py::gil_scoped_release release;
        try {
          return SolutionHandle{c.input, pc::solve(input.problem, load, input.solver, report)};
        } catch (const pc::ModelLimitError& e) {
          throw pc::in_case_terms(e, input);
        }
      },
      py::arg("case"), py::arg("progress"));
  m.def(
      "sweep",
      [](const CaseHandle& c, const std::string& quantity, const std::vector<double>& values,
         const py::object& progress) {
        const pc::Case& input = *c.input;
        const pc::LoadQuantity q = pc::load_quantity(quantity, "sweep.quantity");
        pc::Progress report = make_progress(progress);
        py::gil_scoped_release release;
        return SweepHandle{c.input, pc::sweep(input.problem, q, values, input.solver, report)};
      },
      py::arg("case"), py::arg("quantity"), py::arg("values"), py::arg("progress"));
  m.def(
      "compare",
      [](const CaseHandle& c, const py::object& progress) {
        const pc::Case& input = *c.input;
        const pc::LoadSpec& load = case_load(input, "compare");
        pc::Progress report = make_progress(progress);
        py::gil_scoped_release release;
        return CompareHandle{c.input, pc::compare(input.problem, load, input.solver, report)};
      },
      py::arg("case"), py::arg("progress"));
  m.def(
      "stress",
      [](const CaseHandle& c, const py::object& progress) {
        const pc::Case& input = *c.input;
        const pc::LoadSpec& load = case_load(input, "stress");
        if (input.solver.method == pc::Method::both)
          throw pc::InputError("solver.method", "\"both\"",
                               "stress runs one method: \"localization\" or \"fft\"");
        pc::Progress report = make_progress(progress);
        py::gil_scoped_release release;
        try {
          return StressHandle{
              c.input, pc::stress_report(input.problem, load, input.solver, input.stress, report)};
        } catch (const pc::ModelLimitError& e) {
          throw pc::in_case_terms(e, input);
        }
      },
      py::arg("case"), py::arg("progress"));
  // Design studies: the case's tables (as the Python Case holds them) with one key varied.
  m.def(
      "design_solve",
      [](const py::dict& tables, const std::string& base_dir, const std::string& source,
         const std::string& key, double from, double to, const std::vector<std::string>& texts,
         int samples, const py::object& progress) {
        const pc::CaseTables case_tables = to_tables(tables, "");
        std::vector<pc::DesignTarget> targets;
        for (const std::string& t : texts) targets.push_back(pc::parse_design_target(t));
        pc::DesignOptions options;
        options.samples = samples;
        pc::Progress report = make_progress(progress);
        nlohmann::json out;
        {
          py::gil_scoped_release release;
          out = pc::design_json(pc::design_case(case_tables, base_dir, source, key, from, to,
                                                targets, options, report));
        }
        return to_python(out);
      },
      py::arg("tables"), py::arg("base_dir"), py::arg("source"), py::arg("key"), py::arg("from"),
      py::arg("to"), py::arg("targets"), py::arg("samples"), py::arg("progress"));
  m.def(
      "design_map",
      [](const py::dict& tables, const std::string& base_dir, const std::string& source,
         const std::string& key1, const std::vector<double>& values1, const std::string& key2,
         const std::vector<double>& values2, const std::vector<std::string>& texts,
         const py::object& progress) {
        const pc::CaseTables case_tables = to_tables(tables, "");
        std::vector<pc::DesignTarget> targets;
        for (const std::string& t : texts) targets.push_back(pc::parse_design_target(t));
        for (const auto* v : {&values1, &values2}) {
          if (v->size() < 2 || v->size() > 1000)
            throw pc::InputError("values", std::to_string(v->size()) + " values",
                                 "2 to 1000 values per key");
          for (std::size_t k = 0; k < v->size(); ++k)
            if (!std::isfinite((*v)[k]) || (k > 0 && !((*v)[k] > (*v)[k - 1])))
              throw pc::InputError("values", pc::format_value((*v)[k]),
                                   "finite values that increase (each once)");
        }
        const pc::DesignAxis first{pc::canonical_case_key(key1), values1};
        const pc::DesignAxis second{pc::canonical_case_key(key2), values2};
        pc::Progress report = make_progress(progress);
        std::optional<pc::DesignMap> map;
        {
          py::gil_scoped_release release;
          map = pc::design_map(case_tables, base_dir, source, first, second, targets, report);
        }
        const std::size_t n1 = values1.size(), n2 = values2.size();
        py::dict results;
        for (std::size_t r = 0; r < map->results.size(); ++r) {
          py::array_t<double> a({n1, n2});
          auto view = a.mutable_unchecked<2>();
          for (std::size_t i = 0; i < n1; ++i)
            for (std::size_t j = 0; j < n2; ++j)
              view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) = map->at(r, i, j);
          results[py::str(map->results[r])] = a;
        }
        py::list status;
        py::array_t<bool> feasible({n1, n2});
        auto fv = feasible.mutable_unchecked<2>();
        for (std::size_t i = 0; i < n1; ++i) {
          py::list row;
          for (std::size_t j = 0; j < n2; ++j) {
            row.append(map->status[i * n2 + j]);
            fv(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(j)) =
                map->feasible[i * n2 + j];
          }
          status.append(row);
        }
        py::dict out;
        out["keys"] = py::make_tuple(first.key, second.key);
        out["results"] = results;
        out["status"] = status;
        out["feasible"] = feasible;
        out["method"] = pc::to_string(map->method);
        out["seconds"] = map->seconds;
        return out;
      },
      py::arg("tables"), py::arg("base_dir"), py::arg("source"), py::arg("key1"),
      py::arg("values1"), py::arg("key2"), py::arg("values2"), py::arg("targets"),
      py::arg("progress"));
  m.def(
      "write_files",
      [](const std::string& dir, const py::list& files, bool force) {
        std::vector<pc::OutputFile> out;
        for (const auto item : files) {
          const auto pair = item.cast<py::tuple>();
          out.push_back({pair[0].cast<std::string>(), pair[1].cast<std::string>()});
        }
        py::gil_scoped_release release;
        pc::write_output_folder(dir, out, force);
      },
      py::arg("dir"), py::arg("files"), py::arg("force") = false);
}
