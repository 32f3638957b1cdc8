// The embedded CPython interpreter, shared by the parser (python_parser.cpp) and the source
// decoder (source_encoding.cpp): start-up, the global lock, owned references, exceptions. Private
// to src/codebt.
#pragma once

#define PY_SSIZE_T_CLEAN
#include <Python.h>

#include <string>
#include <utility>

namespace btcheck::codebt::embedded {

// Starts the interpreter on first use (isolated: no environment variables, no site import, no
// signal handlers); throws std::runtime_error when it cannot start.
void ensure_interpreter();

// Holds Python's global lock for its scope, from whichever thread.
class GilLock {
 public:
  GilLock() : state_(PyGILState_Ensure()) {}
  ~GilLock() { PyGILState_Release(state_); }
  GilLock(const GilLock&) = delete;
  GilLock& operator=(const GilLock&) = delete;

 private:
  PyGILState_STATE state_;
};

// Python's cyclic garbage collector paused for its scope. A parse builds an AST of new objects
// with no cycles; each collection walks all of them, which made big parses superlinear.
class GcPause {
 public:
  GcPause() : was_enabled_(PyGC_Disable() != 0) {}
  ~GcPause() {
    if (was_enabled_) PyGC_Enable();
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
  ~PyRef() { Py_XDECREF(object_); }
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
