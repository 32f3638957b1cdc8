#include "codebt/embedded_python.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <type_traits>

#include <fmt/format.h>

namespace btcheck::codebt::embedded {

PythonApi detail::loaded;

namespace {

// The library opened when the process has no Python of its own: the one btcheck was built
// against (its file name, set by CMake), or BTCHECK_LIBPYTHON's path or name. The variable lets a
// user point at a library outside the loader's path, and the tests make Python unloadable.
std::string library_name() {
  const char* chosen = std::getenv("BTCHECK_LIBPYTHON");
  return chosen != nullptr && *chosen != '\0' ? chosen : BTCHECK_LIBPYTHON_NAME;
}

// Where CPython's symbols come from. A process that already has them (a Python host that loads
// btcheck as an extension, or a program linked with libpython, such as the tests) must use its
// own: a second libpython would be a second interpreter. Otherwise libpython is opened with
// RTLD_GLOBAL, since Python's own extension modules (codecs in lib-dynload) are not linked with
// it and find its symbols in the global scope. It is never closed: the interpreter lives until
// the process exits.
void* open_python(std::string& name) {
  if (dlsym(RTLD_DEFAULT, "Py_IsInitialized") != nullptr) {
    name = "this process";
    return RTLD_DEFAULT;
  }
  name = library_name();
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_GLOBAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw PythonUnavailable(fmt::format(
        "the Code-BT parser needs Python {}.{}'s shared library, and {} cannot be loaded ({})",
        PY_MAJOR_VERSION, PY_MINOR_VERSION, name, why != nullptr ? why : "no reason given"));
  }
  return handle;
}

// Every entry of the table, or an error naming the first one missing. The table is filled only
// when complete, so that no caller ever sees half of it.
PythonApi resolve(void* handle, const std::string& name) {
  PythonApi api;
  const auto find = [&](auto& entry, const char* symbol) {
    void* address = dlsym(handle, symbol);
    if (address == nullptr)
      throw PythonUnavailable(fmt::format("{} has no `{}`: it is not Python {}.{}'s library", name,
                                          symbol, PY_MAJOR_VERSION, PY_MINOR_VERSION));
    entry = reinterpret_cast<std::remove_reference_t<decltype(entry)>>(address);
  };
#define BTCHECK_PYTHON_FIND(symbol) find(api.symbol, #symbol);
  BTCHECK_PYTHON_SYMBOLS(BTCHECK_PYTHON_FIND)
#undef BTCHECK_PYTHON_FIND
  // The headers' struct layouts (PyConfig, the objects' fields) hold for one minor version.
  const unsigned long version = *api.Py_Version;
  if ((version >> 16) != (PY_VERSION_HEX >> 16))
    throw PythonUnavailable(fmt::format("{} is Python {}.{}; btcheck was built for Python {}.{}",
                                        name, version >> 24, (version >> 16) & 0xff,
                                        PY_MAJOR_VERSION, PY_MINOR_VERSION));
  return api;
}

void start_interpreter() {
  const PythonApi& api = py();
  PyConfig config;
  api.PyConfig_InitIsolatedConfig(&config);
  config.site_import = 0;  // nothing beyond the core is needed to parse
  config.install_signal_handlers = 0;
  config.write_bytecode = 0;
  config.buffered_stdio = 0;
  // Compiling (for the nested-blocks check) warns about code such as `x is 1`; Python would print
  // the warning to btcheck's stderr. Findings are btcheck's to report.
  PyStatus status = api.PyWideStringList_Append(&config.warnoptions, L"ignore");
  if (!api.PyStatus_Exception(status)) status = api.Py_InitializeFromConfig(&config);
  api.PyConfig_Clear(&config);
  if (api.PyStatus_Exception(status)) {
    throw std::runtime_error(fmt::format("cannot start the embedded Python interpreter: {}",
                                         status.err_msg != nullptr ? status.err_msg : "unknown"));
  }
  // Release the global lock taken by initialisation: every parse takes it with
  // PyGILState_Ensure, from whichever thread it runs on.
  api.PyEval_SaveThread();
}

}  // namespace

std::string PythonUnavailable::help() {
  return fmt::format(
      "install it (Debian, Ubuntu: `apt install libpython{0}.{1}`; elsewhere the package that "
      "holds libpython{0}.{1}.so), or set BTCHECK_LIBPYTHON to its path; XML trees need no Python",
      PY_MAJOR_VERSION, PY_MINOR_VERSION);
}

void ensure_interpreter() {
  // CPython's state is per process; loading and starting it is the one process-wide side effect
  // here. A failure leaves the flag unset: the next call tries again and reports it again.
  static std::once_flag started;
  std::call_once(started, [] {
    std::string name;
    void* handle = open_python(name);
    detail::loaded = resolve(handle, name);
    // A host that runs Python already owns the interpreter (and its lock).
    if (!py().Py_IsInitialized()) start_interpreter();
  });
}

std::string utf8_of(PyObject* object) {
  if (object == nullptr || !PyUnicode_Check(object)) return {};
  Py_ssize_t size = 0;
  const char* data = py().PyUnicode_AsUTF8AndSize(object, &size);
  if (data == nullptr) {
    py().PyErr_Clear();  // a lone surrogate cannot be encoded; say what it was, not crash
    return "<unprintable>";
  }
  return std::string(data, static_cast<std::size_t>(size));
}

std::string repr_of(PyObject* object) {
  PyRef repr(py().PyObject_Repr(object));
  if (!repr) {
    py().PyErr_Clear();
    return "<unprintable>";
  }
  return utf8_of(repr.get());
}

PendingException::PendingException() {
  PyObject* t = nullptr;
  PyObject* v = nullptr;
  PyObject* tb = nullptr;
  py().PyErr_Fetch(&t, &v, &tb);
  py().PyErr_NormalizeException(&t, &v, &tb);
  type = PyRef(t);
  value = PyRef(v);
  traceback = PyRef(tb);
}

std::string PendingException::type_name() const {
  return type ? reinterpret_cast<PyTypeObject*>(type.get())->tp_name : "error";
}

std::string PendingException::message() const {
  PyRef text(value ? py().PyObject_Str(value.get()) : nullptr);
  if (!text) py().PyErr_Clear();
  return text ? utf8_of(text.get()) : std::string();
}

std::string PendingException::describe() const {
  const std::string text = message();
  return text.empty() ? type_name() : type_name() + ": " + text;
}

PyRef attribute(PyObject* node, const char* name) {
  PyRef value(py().PyObject_GetAttrString(node, name));
  if (!value) py().PyErr_Clear();
  return value;
}

long long_attribute(PyObject* node, const char* name, long fallback) {
  PyRef value(py().PyObject_GetAttrString(node, name));
  if (!value || value.get() == none()) {
    py().PyErr_Clear();
    return fallback;
  }
  const long result = py().PyLong_AsLong(value.get());
  if (result == -1 && py().PyErr_Occurred()) {
    py().PyErr_Clear();
    return fallback;
  }
  return result;
}

}  // namespace btcheck::codebt::embedded
