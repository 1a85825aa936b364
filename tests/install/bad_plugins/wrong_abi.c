/* A plugin that claims to be built against another sarbench version: the
 * host must refuse it (exit 2) before calling anything else. */
const char* sarbench_plugin_abi_version(void) { return "0.0.1/1"; }
const char* sarbench_plugin_name(void) { return "wrong_abi"; }
const char* sarbench_plugin_version(void) { return "1.0.0"; }
void sarbench_plugin_register(void) {
  /* never reached */
  *(volatile int*)0 = 0;
}
