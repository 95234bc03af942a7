#pragma once
#include <stdexcept>
#include <string>

namespace hexforge::kernel {

// Base of every error the kernel reports to users; what() is one readable line.
class KernelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A change would break a mesh invariant (DESIGN.md); the change was not made.
class InvariantViolation : public KernelError {
 public:
  using KernelError::KernelError;
};

// A delta does not fit the mesh it is applied to (wrong base state, bad ids).
class DeltaMismatch : public KernelError {
 public:
  using KernelError::KernelError;
};

}  // namespace hexforge::kernel
