// Must NOT compile: result_format/ sits below experiments/ and analysis/.
#include "experiments/runner/runner.hpp"
