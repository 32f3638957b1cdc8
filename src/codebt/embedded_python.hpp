// The embedded CPython interpreter, shared by the parser (python_parser.cpp) and the source
// decoder (source_encoding.cpp): loading libpython, start-up, the global lock, owned references,
// exceptions. Private to src/codebt.
//
// btcheck is not linked with libpython (docs/codebt.md, "Loading Python"): XML-only commands
// must start like a small C++ program. Every CPython function and object used here is reached
// through the table py() returns, resolved with dlsym at first use. CPython's headers give the
// types, the struct layouts and each entry's exact signature; macros that name a function or an
// object of libpython (Py_None, Py_XDECREF, PyFloat_Check, ...) are replaced by the helpers
// below. A direct call does not link: the CLI has no libpython to resolve it from.
#pragma once

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace btcheck::codebt::embedded {

// Every CPython function and object btcheck uses (grep this list before adding a call).
#define BTCHECK_PYTHON_SYMBOLS(X)  \
  X(Py_IsInitialized)              \
  X(Py_Version)                    \
  X(PyConfig_InitIsolatedConfig)   \
  X(PyConfig_Clear)                \
  X(PyWideStringList_Append)       \
  X(PyStatus_Exception)            \
  X(Py_InitializeFromConfig)       \
  X(PyEval_SaveThread)             \
  X(PyGILState_Ensure)             \
  X(PyGILState_Release)            \
  X(PyGC_Disable)                  \
  X(PyGC_Enable)                   \
  X(Py_DecRef)                     \
  X(Py_CompileStringExFlags)       \
  X(PyErr_Clear)                   \
  X(PyErr_Occurred)                \
  X(PyErr_Fetch)                   \
  X(PyErr_NormalizeException)      \
  X(PyErr_ExceptionMatches)        \
  X(PyObject_GetAttrString)        \
  X(PyObject_Repr)                 \
  X(PyObject_Str)                  \
  X(PyType_IsSubtype)              \
  X(PyLong_AsLong)                 \
  X(PyUnicode_AsUTF8AndSize)       \
  X(PyUnicode_Decode)              \
  X(PyUnicodeDecodeError_GetStart) \
  X(PyExc_SyntaxError)             \
  X(PyExc_UnicodeDecodeError)      \
  X(_Py_NoneStruct)                \
  X(_Py_TrueStruct)                \
  X(_Py_EllipsisObject)            \
  X(PyBool_Type)                   \
  X(PyFloat_Type)

// The addresses of those symbols, typed by CPython's own declarations: a function's pointer, or
// a pointer to the object (PyExc_SyntaxError is then a PyObject**).
struct PythonApi {
#define BTCHECK_PYTHON_MEMBER(name) decltype(&::name) name = nullptr;
  BTCHECK_PYTHON_SYMBOLS(BTCHECK_PYTHON_MEMBER)
#undef BTCHECK_PYTHON_MEMBER
};

// libpython cannot be loaded, lacks a symbol, or is another version than the headers'. The
// message says which library and what to install.
class PythonUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // What to do about it, for the help line.
  static std::string help();
};

// Loads libpython (once: later calls return at once) and starts the interpreter, unless the
// process already runs one (a Python host): isolated, no environment variables, no site import,
// no signal handlers. Throws PythonUnavailable when libpython cannot be used, std::runtime_error
// when the interpreter does not start.
void ensure_interpreter();

namespace detail {
extern PythonApi loaded;  // filled once, by ensure_interpreter()
}  // namespace detail

// The table; only valid after ensure_interpreter() returned.
inline const PythonApi& py() {
  return detail::loaded;
}

// Replacements for the CPython macros that name libpython's objects.
inline PyObject* none() {
  return py()._Py_NoneStruct;
}
inline bool is_true(PyObject* object) {
  return object == reinterpret_cast<PyObject*>(py()._Py_TrueStruct);
}
inline bool is_ellipsis(PyObject* object) {
  return object == py()._Py_EllipsisObject;
}
inline bool is_bool(PyObject* object) {
  return Py_IS_TYPE(object, py().PyBool_Type);
}
inline bool is_float(PyObject* object) {
  return Py_IS_TYPE(object, py().PyFloat_Type) ||
         py().PyType_IsSubtype(Py_TYPE(object), py().PyFloat_Type) != 0;
}

// Holds Python's global lock for its scope, from whichever thread.
class GilLock {
 public:
  GilLock() : state_(py().PyGILState_Ensure()) {}
  ~GilLock() { py().PyGILState_Release(state_); }
  GilLock(const GilLock&) = delete;
  GilLock& operator=(const GilLock&) = delete;

 private:
  PyGILState_STATE state_;
};

// Python's cyclic garbage collector paused for its scope. A parse builds an AST of new objects
// with no cycles; each collection walks all of them, which made big parses superlinear.
class GcPause {
 public:
  GcPause() : was_enabled_(py().PyGC_Disable() != 0) {}
  ~GcPause() {
    if (was_enabled_) py().PyGC_Enable();
  }
  GcPause(const GcPause&) = delete;
  GcPause& operator=(const GcPause&) = delete;

 private:
  bool was_enabled_;
};

// An owned reference.
class PyRef {
 public:
  PyRef() = default;
  explicit PyRef(PyObject* object) : object_(object) {}
  ~PyRef() {
    if (object_ != nullptr) py().Py_DecRef(object_);
  }
  PyRef(PyRef&& other) noexcept : object_(other.object_) { other.object_ = nullptr; }
  PyRef& operator=(PyRef&& other) noexcept {
    std::swap(object_, other.object_);
    return *this;
  }
  PyRef(const PyRef&) = delete;
  PyRef& operator=(const PyRef&) = delete;

  PyObject* get() const { return object_; }
  explicit operator bool() const { return object_ != nullptr; }

 private:
  PyObject* object_ = nullptr;
};

// A str as UTF-8 ("" for anything else, "<unprintable>" for a lone surrogate).
std::string utf8_of(PyObject* object);
// repr(object) as UTF-8.
std::string repr_of(PyObject* object);

// The exception being handled, taken from Python (which then has none pending).
struct PendingException {
  PyRef type;
  PyRef value;
  PyRef traceback;

  PendingException();
  std::string type_name() const;
  // str(exception), as Python prints it after the type.
  std::string message() const;
  // "Type: message", or the type alone when there is no message (MemoryError).
  std::string describe() const;
};

// An attribute of a Python object (an AST node's field), or null.
PyRef attribute(PyObject* node, const char* name);
// An int attribute, or `fallback` when it is missing or None.
long long_attribute(PyObject* node, const char* name, long fallback);

}  // namespace btcheck::codebt::embedded
