// SPDX-License-Identifier: BSD-3-Clause
// scene.hpp stands on its own: this file includes nothing else, and is
// compiled with -Wall -Wextra -pedantic -Werror (a build failure otherwise).
#include <lib3dsc/scene.hpp>
