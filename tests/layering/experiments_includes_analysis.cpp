// Must NOT compile: experiments/ may not include analysis/ headers.
#include "analysis/results_set.hpp"
