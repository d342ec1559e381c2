/// @file
/// fascia._fascia: the compiled part of the Python module (docs/python.md). A `Simulation` holds
/// a model built from a scene and a Session (sim/session.hpp) that steps and steers it. Every
/// array it returns is a copy (a NumPy array that owns its data), so it stays valid however the
/// simulation goes on.

#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include "fascia/forces/frame_kinematics.hpp"
#include "fascia/scene/scene_loader.hpp"
#include "fascia/sim/body_output.hpp"
#include "fascia/builders/build_model.hpp"
#include "fascia/sim/session.hpp"

namespace py = pybind11;
using namespace fascia;

namespace {

/// rows x cols doubles, copied.
py::array_t<double> matrix_array(const std::vector<double>& values, py::ssize_t rows, py::ssize_t cols) {
  py::array_t<double> out({rows, cols});
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

py::array_t<double> points_array(const std::vector<Vec3>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (const Vec3& p : points) {
    *d++ = p.x();
    *d++ = p.y();
    *d++ = p.z();
  }
  return out;
}

/// A VTK point array as NumPy: (n,) scalars, (n, 3) vectors, (n, 3, 3) tensors (row major).
py::array_t<double> point_data_array(const PointArray& a, std::size_t n) {
  const py::ssize_t rows = static_cast<py::ssize_t>(n);
  if (a.components == 1) {
    py::array_t<double> out(rows);
    std::copy(a.values.begin(), a.values.end(), out.mutable_data());
    return out;
  }
  if (a.components == 9) {
    py::array_t<double> out({rows, py::ssize_t{3}, py::ssize_t{3}});
    std::copy(a.values.begin(), a.values.end(), out.mutable_data());
    return out;
  }
  return matrix_array(a.values, rows, a.components);
}

/// The cells of a surface as triangles (quads split along their first diagonal).
py::array_t<int> triangles_array(const VtuData& d) {
  std::vector<int> t;
  for (const std::vector<int>& c : d.cells)
    for (std::size_t k = 1; k + 1 < c.size(); ++k) t.insert(t.end(), {c[0], c[k], c[k + 1]});
  py::array_t<int> out({static_cast<py::ssize_t>(t.size() / 3), py::ssize_t{3}});
  std::copy(t.begin(), t.end(), out.mutable_data());
  return out;
}

py::dict vtu_dict(const VtuData& d) {
  py::dict out;
  out["points"] = points_array(d.points);
  for (const PointArray& a : d.point_data) out[py::str(a.name)] = point_data_array(a, d.points.size());
  return out;
}

const char* status_name(RunStatus s) { return run_status_name(s); }

/// A Newton monitor that lets Ctrl-C through: at each residual it takes the GIL back for a moment
/// and asks Python whether a signal is pending; if so the solve stops (SolveInterrupted) and the
/// call raises KeyboardInterrupt once the GIL is held again.
NewtonMonitor interrupt_monitor(bool& interrupted) {
  return [&interrupted](const NewtonProgress&) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      interrupted = true;
      throw SolveInterrupted("interrupted from Python (KeyboardInterrupt)");
    }
  };
}

/// Serialises the calls on one simulation from several Python threads: a call waits for the one
/// in progress (a step, with the GIL released) without holding the GIL, so that the stepping
/// thread's monitor can always take the GIL back.
class CallLock {
 public:
  explicit CallLock(std::mutex& m) : m_lock(m, std::defer_lock) {
    py::gil_scoped_release nogil;
    m_lock.lock();
  }

 private:
  std::unique_lock<std::mutex> m_lock;
};

class Simulation {
 public:
  /// `text`: a scene's YAML text named `name` in messages, else a path when `text` is empty.
  Simulation(const std::string& path, const std::string& text, const std::string& name) {
    const SceneSpec spec = text.empty() ? load_scene(path) : load_scene_from_string(text, name);
    m_model = std::make_unique<Model>(build_model(spec));
    m_session = std::make_unique<Session>(*m_model);
  }

  std::string step(int n) {
    CallLock lock(m_mutex);
    return run([&](const NewtonMonitor& m) { return m_session->step(n, m); });
  }
  std::string solve_static() {
    CallLock lock(m_mutex);
    return run([&](const NewtonMonitor& m) { return m_session->solve_static(m); });
  }
  void reset() {
    CallLock lock(m_mutex);
    m_session->reset();
  }
  double time() const {
    CallLock lock(m_mutex);
    return m_session->state().time;
  }
  int step_count() const {
    CallLock lock(m_mutex);
    return m_session->state().step;
  }
  std::string status() const {
    CallLock lock(m_mutex);
    return status_name(m_session->status());
  }
  std::string summary_json() const {
    CallLock lock(m_mutex);
    return summary_text(*m_model, m_session->result());
  }

  bool dynamic() const { return m_model->solver.kind == SolverKind::ImplicitEuler; }
  double dt() const { return m_model->solver.dt; }

  std::vector<std::string> bodies() const {
    std::vector<std::string> names;
    for (const Body& b : m_model->bodies) names.push_back(b.name);
    return names;
  }
  int body_index(const std::string& name) const {
    for (std::size_t b = 0; b < m_model->bodies.size(); ++b)
      if (m_model->bodies[b].name == name) return static_cast<int>(b);
    throw py::key_error("no body is named '" + name + "' (bodies: " + py::str(py::cast(bodies())).cast<std::string>() + ")");
  }

  py::array_t<double> positions(const std::string& body) const {
    CallLock lock(m_mutex);
    const Body& b = m_model->bodies[static_cast<std::size_t>(body_index(body))];
    std::vector<Vec3> x;
    for (int i = b.first_frame; i < b.first_frame + b.frame_count; ++i) x.push_back(frame_position(*m_model, m_session->state(), i));
    return points_array(x);
  }
  py::array_t<double> rotations(const std::string& body) const {
    CallLock lock(m_mutex);
    const Body& b = m_model->bodies[static_cast<std::size_t>(body_index(body))];
    const FrameRotations r = rotations_now();
    py::array_t<double> out({static_cast<py::ssize_t>(b.frame_count), py::ssize_t{3}, py::ssize_t{3}});
    auto a = out.mutable_unchecked<3>();
    for (int k = 0; k < b.frame_count; ++k)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a(k, i, j) = r.rotation[static_cast<std::size_t>(b.first_frame + k)](i, j);
    return out;
  }
  py::dict surface(const std::string& body) const {
    CallLock lock(m_mutex);
    const int b = body_index(body);
    const VtuData d = surface_output(*m_model, b, m_session->state(), rotations_now());
    py::dict out = vtu_dict(d);
    out["triangles"] = triangles_array(d);
    out["rest_points"] = points_array(m_model->bodies[static_cast<std::size_t>(b)].surface_skin.rest_position);
    return out;
  }
  py::dict integration_points(const std::string& body) const {
    CallLock lock(m_mutex);
    return vtu_dict(points_output(*m_model, body_index(body), m_session->state(), rotations_now()));
  }

  void set_load(int load, const Vec3& force) {
    CallLock lock(m_mutex);
    m_session->set_load_force(load, force);
  }
  void scale_load(int load, double factor) {
    CallLock lock(m_mutex);
    m_session->scale_load(load, factor);
  }
  void set_gravity(const Vec3& g) {
    CallLock lock(m_mutex);
    m_session->set_gravity(g);
  }
  void move_constraint(int c, const Vec3& translation) {
    CallLock lock(m_mutex);
    m_session->move_constraint(c, translation);
  }
  int grab(const std::string& body, const Vec3& point, const std::optional<Vec3>& target, std::optional<double> stiffness) {
    CallLock lock(m_mutex);
    const int b = body_index(body);
    return m_session->grab(b, point, target.value_or(point), stiffness.value_or(m_session->default_grab_stiffness(b)));
  }
  void move_grab(int id, const Vec3& target) {
    CallLock lock(m_mutex);
    m_session->move_grab(id, target);
  }
  void release(int id) {
    CallLock lock(m_mutex);
    m_session->release(id);
  }

 private:
  FrameRotations rotations_now() const {
    FrameRotations r;
    r.update(*m_model, m_session->state());
    return r;
  }

  template <class Call>
  std::string run(Call&& call) {
    bool interrupted = false;
    RunStatus status;
    {
      py::gil_scoped_release nogil;
      status = call(interrupt_monitor(interrupted));
    }
    if (interrupted) throw py::error_already_set();
    return status_name(status);
  }

  std::unique_ptr<Model> m_model;
  std::unique_ptr<Session> m_session;
  mutable std::mutex m_mutex;
};

}  // namespace

PYBIND11_MODULE(_fascia, m) {
  m.doc() = "Fascia: frame-based meshless simulation of soft and connective tissue (compiled part)";
  py::register_exception<SceneError>(m, "SceneError", PyExc_ValueError);

  py::class_<Simulation>(m, "_Simulation")
      .def(py::init<const std::string&, const std::string&, const std::string&>(), py::arg("path"), py::arg("text"),
           py::arg("name"))
      .def("step", &Simulation::step, py::arg("n") = 1)
      .def("solve_static", &Simulation::solve_static)
      .def("reset", &Simulation::reset)
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("step_count", &Simulation::step_count)
      .def_property_readonly("status", &Simulation::status)
      .def_property_readonly("bodies", &Simulation::bodies)
      .def_property_readonly("dynamic", &Simulation::dynamic)
      .def_property_readonly("dt", &Simulation::dt)
      .def("summary_json", &Simulation::summary_json)
      .def("positions", &Simulation::positions, py::arg("body"))
      .def("rotations", &Simulation::rotations, py::arg("body"))
      .def("surface", &Simulation::surface, py::arg("body"))
      .def("integration_points", &Simulation::integration_points, py::arg("body"))
      .def("set_load", &Simulation::set_load, py::arg("load"), py::arg("force"))
      .def("scale_load", &Simulation::scale_load, py::arg("load"), py::arg("factor"))
      .def("set_gravity", &Simulation::set_gravity, py::arg("gravity"))
      .def("move_constraint", &Simulation::move_constraint, py::arg("constraint"), py::arg("translation"))
      .def("grab", &Simulation::grab, py::arg("body"), py::arg("point"), py::arg("target") = py::none(),
           py::arg("stiffness") = py::none())
      .def("move_grab", &Simulation::move_grab, py::arg("id"), py::arg("target"))
      .def("release", &Simulation::release, py::arg("id"));
}
