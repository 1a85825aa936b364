/* A valid shared library without the SARBENCH_PLUGIN entry points. */
int not_a_sarbench_plugin(void) { return 42; }
