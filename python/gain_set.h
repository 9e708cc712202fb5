// A gain set as Python sees it: the 13 gains and the controller options the
// set was tuned with, as a gain file holds them (io/gain_file.h).
#pragma once

#include <pybind11/pybind11.h>

#include "io/gain_file.h"

namespace twbmr::python {

// A GainSet, a path to a gain file, a mapping of the 13 names, or a sequence
// of 13 numbers in kGainNames order; InputError for anything else.
GainFile GainFileFrom(const pybind11::handle& gains);

void BindGainSet(pybind11::module_& m);

}  // namespace twbmr::python
