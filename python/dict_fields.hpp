#pragma once
// Copies of C++ structs into Python dicts, generated from one description per
// struct: a tuple of fields, each a key and how to read it (a member pointer,
// or a function of the struct where the value is converted, e.g. an enum to
// its name), so that a field is named once and every copy has the same keys
// in the same order.
#include <functional>
#include <tuple>

#include <pybind11/pybind11.h>

namespace optbench::python {

namespace py = pybind11;

template <class Get>
struct DictField {
  const char* key;
  Get get;  // a member pointer, or a callable taking the struct
};

// The description of a struct: dict_fields(DictField{"key", &S::member}, ...).
template <class... Get>
constexpr std::tuple<DictField<Get>...> dict_fields(DictField<Get>... fields) {
  return {fields...};
}

// `into` with {key: field of s} appended for every field, in the
// description's order (each value converted as pybind11 converts it).
template <class Struct, class... Get>
py::dict to_dict(const Struct& s, const std::tuple<DictField<Get>...>& fields,
                 py::dict into = py::dict()) {
  std::apply([&](const auto&... f) { ((into[f.key] = std::invoke(f.get, s)), ...); }, fields);
  return into;
}

}  // namespace optbench::python
