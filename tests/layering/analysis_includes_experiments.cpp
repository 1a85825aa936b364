// Must NOT compile: analysis/ may not include experiments/ headers.
#include "experiments/scenario/scenario.hpp"
