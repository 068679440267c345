// Debian's VTK renders only through GLX (docs/stack.md §3), so renders need an X server. When none
// is set in DISPLAY, this starts a private Xvfb that picks a free display itself
// (-displayfd: no race with other servers) for the lifetime of the object.
#pragma once

#include <sys/types.h>

namespace pdp::pipeline {

class PrivateXServer {
 public:
  PrivateXServer();  // throws std::runtime_error when Xvfb cannot be started
  ~PrivateXServer();
  PrivateXServer(const PrivateXServer&) = delete;
  PrivateXServer& operator=(const PrivateXServer&) = delete;

 private:
  pid_t pid_ = -1;  // -1: a display was already set, nothing started
};

}  // namespace pdp::pipeline
