// Must NOT compile: core/ knows nothing of results files.
#include "result_format/columns.hpp"
