#include "codebt/embedded_python.hpp"

#include <mutex>
#include <stdexcept>

#include <fmt/format.h>

namespace btcheck::codebt::embedded {
namespace {

void start_interpreter() {
  PyConfig config;
  PyConfig_InitIsolatedConfig(&config);
  config.site_import = 0;  // nothing beyond the core is needed to parse
  config.install_signal_handlers = 0;
  config.write_bytecode = 0;
  config.buffered_stdio = 0;
  // Compiling (for the nested-blocks check) warns about code such as `x is 1`; Python would print
  // the warning to btcheck's stderr. Findings are btcheck's to report.
  PyStatus status = PyWideStringList_Append(&config.warnoptions, L"ignore");
  if (!PyStatus_Exception(status)) status = Py_InitializeFromConfig(&config);
  PyConfig_Clear(&config);
  if (PyStatus_Exception(status)) {
    throw std::runtime_error(fmt::format("cannot start the embedded Python interpreter: {}",
                                         status.err_msg != nullptr ? status.err_msg : "unknown"));
  }
  // Release the global lock taken by initialisation: every parse takes it with
  // PyGILState_Ensure, from whichever thread it runs on.
  PyEval_SaveThread();
}

}  // namespace

void ensure_interpreter() {
  // CPython's state is per process; starting it is the one process-wide side effect here.
  static std::once_flag started;
  std::call_once(started, [] {
    if (!Py_IsInitialized()) start_interpreter();
  });
}

std::string utf8_of(PyObject* object) {
  if (object == nullptr || !PyUnicode_Check(object)) return {};
  Py_ssize_t size = 0;
  const char* data = PyUnicode_AsUTF8AndSize(object, &size);
  if (data == nullptr) {
    PyErr_Clear();  // a lone surrogate cannot be encoded; say what it was, not crash
    return "<unprintable>";
  }
  return std::string(data, static_cast<std::size_t>(size));
}

std::string repr_of(PyObject* object) {
  PyRef repr(PyObject_Repr(object));
  if (!repr) {
    PyErr_Clear();
    return "<unprintable>";
  }
  return utf8_of(repr.get());
}

PendingException::PendingException() {
  PyObject* t = nullptr;
  PyObject* v = nullptr;
  PyObject* tb = nullptr;
  PyErr_Fetch(&t, &v, &tb);
  PyErr_NormalizeException(&t, &v, &tb);
  type = PyRef(t);
  value = PyRef(v);
  traceback = PyRef(tb);
}

std::string PendingException::type_name() const {
  return type ? reinterpret_cast<PyTypeObject*>(type.get())->tp_name : "error";
}

std::string PendingException::message() const {
  PyRef text(value ? PyObject_Str(value.get()) : nullptr);
  if (!text) PyErr_Clear();
  return text ? utf8_of(text.get()) : std::string();
}

std::string PendingException::describe() const {
  const std::string text = message();
  return text.empty() ? type_name() : type_name() + ": " + text;
}

PyRef attribute(PyObject* node, const char* name) {
  PyRef value(PyObject_GetAttrString(node, name));
  if (!value) PyErr_Clear();
  return value;
}

long long_attribute(PyObject* node, const char* name, long fallback) {
  PyRef value(PyObject_GetAttrString(node, name));
  if (!value || value.get() == Py_None) {
    PyErr_Clear();
    return fallback;
  }
  const long result = PyLong_AsLong(value.get());
  if (result == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    return fallback;
  }
  return result;
}

}  // namespace btcheck::codebt::embedded
