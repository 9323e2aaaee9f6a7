#pragma once
// Registries of named choices: equations of state (-mcsph_<body>_eos, eos= in the material table), strength models
// (-mcsph_<body>_strength, strength=), von Mises limiters (-mcsph_yield_limiter) and kernels (-mcsph_kernel); the
// cases have theirs in case.hpp. Each is a PetscFunctionList of setters filled once by an idempotent XRegisterAll
// (emptied by PetscFinalize) from one table, name written once: adding a choice is one XRegister line. A setter
// configures the object the choice belongs to (the enum the hot path switches on stays in that object); the
// registry reads the option with PetscOptionsFList, lists the names and descriptions in -help, and an unknown name
// is an error listing the valid ones.
#include <string>
#include <utility>
#include <vector>
#include <petscsys.h>
#include "mcsph/eos.hpp"
#include "mcsph/kernels/kernel.hpp"
#include "mcsph/material.hpp"
#include "mcsph/strength.hpp"

namespace mcsph {
// The registry of choices that configure a T. The name of a configured T is that of the first registered setter
// that gives the same Key (the enum the setter sets), so a name is written only at its registration.
template <class T, class Key>
class Registry {
public:
  using SetFn = PetscErrorCode (*)(T *);
  using KeyFn = Key (*)(const T &);

  Registry(const char what[], KeyFn key) : what_(what), key_(key) { }

  [[nodiscard]] bool Empty() const noexcept { return !list_; }

  // Adds a choice, or replaces the setter and description of a registered name.
  PetscErrorCode Add(const char name[], SetFn set, const char description[])
  {
    PetscFunctionBeginUser;
    PetscCall(PetscFunctionListAdd(&list_, name, set));
    for (auto &e : entries_)
      if (e.first == name) {
        e.second = description;
        PetscFunctionReturn(0);
      }
    entries_.emplace_back(name, description);
    PetscFunctionReturn(0);
  }

  PetscErrorCode Destroy()
  {
    PetscFunctionBeginUser;
    PetscCall(PetscFunctionListDestroy(&list_));
    entries_.clear();
    PetscFunctionReturn(0);
  }

  // The setter of name, or null when nobody registered it.
  PetscErrorCode Find(const char name[], SetFn *set) const
  {
    PetscFunctionBeginUser;
    *set = nullptr;
    PetscCall(PetscFunctionListFind(list_, name, set));
    PetscFunctionReturn(0);
  }

  // The registered names in registration order, joined by sep.
  [[nodiscard]] std::string Names(const char sep[]) const
  {
    std::string s;
    for (const auto &e : entries_) s += (s.empty() ? "" : sep) + e.first;
    return s;
  }

  // The registered names in registration order.
  [[nodiscard]] std::vector<std::string> List() const
  {
    std::vector<std::string> names;
    for (const auto &e : entries_) names.push_back(e.first);
    return names;
  }

  // "title: name (description), name (description) ...": the -help text of the option.
  [[nodiscard]] std::string Help(const char title[]) const
  {
    std::string s = title;
    for (size_t k = 0; k < entries_.size(); k++)
      s += (k ? ", " : ": ") + entries_[k].first + " (" + entries_[k].second + ")";
    return s;
  }

  // The name of the choice that configured obj (its key), or null when no registered setter gives that key.
  [[nodiscard]] const char *NameOf(const T &obj) const
  {
    for (const auto &e : entries_) {
      SetFn set = nullptr;
      T     probe{};
      if (PetscFunctionListFind(list_, e.first.c_str(), &set) || !set || (*set)(&probe)) continue;
      if (key_(probe) == key_(obj)) return e.first.c_str();
    }
    return nullptr;
  }

  // Applies the setter of name to obj; an unknown name is an error that starts with where and lists the valid names.
  PetscErrorCode Set(const char name[], const char where[], T *obj) const
  {
    SetFn set;
    PetscFunctionBeginUser;
    PetscCall(Find(name, &set));
    PetscCheck(set, PETSC_COMM_SELF, PETSC_ERR_ARG_UNKNOWN_TYPE, "%sunknown %s '%s'; valid: %s", where, what_, name,
               Names(", ").c_str());
    PetscCall((*set)(obj));
    PetscFunctionReturn(0);
  }

  // Reads option opt (PetscOptionsFList: -help lists the names after text) and, when it is given, applies the named
  // setter to obj; the default shown is obj's own choice. PetscOptionsFList accepts any string, so an unknown name
  // is checked here, with the message PetscOptionsEList gives.
  PetscErrorCode Options(PetscOptionItems *PetscOptionsObject, const char opt[], const char text[], const char man[],
                         T *obj, PetscBool *set = nullptr) const
  {
    const char *current = NameOf(*obj);
    char        value[256];
    PetscBool   flg = PETSC_FALSE;
    SetFn       fn;

    PetscFunctionBeginUser;
    PetscCheck(current, PETSC_COMM_SELF, PETSC_ERR_PLIB, "The default of %s is no registered %s", opt, what_);
    PetscCall(PetscOptionsFList(opt, text, man, list_, current, value, sizeof(value), &flg));
    if (set) *set = flg;
    if (!flg) PetscFunctionReturn(0);
    PetscCall(Find(value, &fn));
    PetscCheck(fn, PETSC_COMM_SELF, PETSC_ERR_USER, "Unknown option %s for %s. Available options: %s", value, opt,
               Names(" ").c_str());
    PetscCall((*fn)(obj));
    PetscFunctionReturn(0);
  }

private:
  const char                                      *what_;
  KeyFn                                            key_;
  PetscFunctionList                                list_ = nullptr;
  std::vector<std::pair<std::string, std::string>> entries_; // name, description
};

using EOSRegistry      = Registry<eos::Model, eos::Type>;
using StrengthRegistry = Registry<Material, StrengthModel>;
using LimiterRegistry  = Registry<strength::Limiter, strength::Limiter>;
using KernelRegistry   = Registry<KernelType, KernelType>;

// Equations of state (src/materials/eos_registry.cpp). A setter makes an eos::Model that EOS (its type; the
// constants come from the material and its options).
PetscErrorCode EOSRegisterAll();
PetscErrorCode EOSRegister(const char name[], EOSRegistry::SetFn set, const char description[]);
PetscErrorCode EOSGetRegistry(const EOSRegistry **reg); // registers all first

// Strength models (src/materials/strength_registry.cpp). A setter makes a material that strength model.
PetscErrorCode StrengthRegisterAll();
PetscErrorCode StrengthRegister(const char name[], StrengthRegistry::SetFn set, const char description[]);
PetscErrorCode StrengthGetRegistry(const StrengthRegistry **reg);

// von Mises limiters (src/materials/strength_registry.cpp).
PetscErrorCode LimiterRegisterAll();
PetscErrorCode LimiterRegister(const char name[], LimiterRegistry::SetFn set, const char description[]);
PetscErrorCode LimiterGetRegistry(const LimiterRegistry **reg);

// SPH kernels (src/kernels/kernel_registry.cpp).
PetscErrorCode KernelRegisterAll();
PetscErrorCode KernelRegister(const char name[], KernelRegistry::SetFn set, const char description[]);
PetscErrorCode KernelGetRegistry(const KernelRegistry **reg);
} // namespace mcsph
