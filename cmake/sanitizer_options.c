/* Linked into every program of a NEATFX_SANITIZE build (CMakeLists.txt): AddressSanitizer's
 * defaults for this project, under whatever ASAN_OPTIONS a test sets. intercept_tls_get_addr=0:
 * up to clang 16 and GCC 13 the runtime's __tls_get_addr interceptor can take a dynamic TLS
 * block (Mesa's llvmpipe, loaded at run time) for a pre-2.25 glibc one, and LeakSanitizer's
 * tracer then crashes at exit ("Tracer caught signal 11") after every test has passed. */
const char* __asan_default_options(void);
const char* __asan_default_options(void) { return "intercept_tls_get_addr=0"; }
