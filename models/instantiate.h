#pragma once
/// @file
/// The scalar list every templated dynamics function is compiled for. Each .cc applies
/// ROBOCERT_FOR_EACH_SCALAR to a macro that spells one explicit instantiation; code that needs
/// another scalar (a larger Jet, a Jet of intervals) includes the matching *_impl.h instead.

#include "models/scalars.h"

#define ROBOCERT_FOR_EACH_SCALAR(X) \
  X(double)                         \
  X(::robocert::Interval)           \
  X(::robocert::Jet<1>)             \
  X(::robocert::Jet<8>)
