/* Minimal FMI 2.0 CS master, for Linux (dlopen) and Windows (LoadLibraryA, cross-compiled with
 * MinGW-w64 and run under Wine by tests/python/test_platforms.py). Hand-written FMI types (no FMI
 * headers needed). Exit 0 on success.
 *
 *   c_master <lib> <guid> <resource-uri>
 *       DualAxisINS checks: a few steps of a stationary vehicle, statuses, a few outputs, one
 *       error path (past the stop time) and Terminate refused in the Error state.
 *   c_master <lib> <guid> <resource-uri> <script>
 *       Any FMU: checks version, types platform and that a wrong GUID is refused, then runs the
 *       script, one FMI call per line (values and VRs from the modelDescription, written by the
 *       test):
 *         setup T0 TSTOP          fmi2SetupExperiment (stop time defined)
 *         enter | exit            fmi2Enter/ExitInitializationMode
 *         r VR X [VR X]...        fmi2SetReal        (likewise i: Integer, b: Boolean); a Real
 *                                 written xHHHHHHHHHHHHHHHH is its IEEE-754 bits (exact everywhere)
 *         d VR X [VR X]...        fmi2SetRealInputDerivatives, order 1
 *         out r|i|b VR            add an output to the printed row
 *         step T H                fmi2DoStep(T, H), then print "= T+H" and the outputs: Reals as
 *                                 the 16 hex digits of their IEEE-754 bits (exact), others decimal
 *       and at its end fmi2Terminate, a fmi2GetReal of an unknown VR (must be fmi2Error with a log
 *       line) and fmi2FreeInstance. */
#ifdef _WIN32
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf in MinGW */
#endif
#include <inttypes.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Windows: dlopen/dlsym/dlclose/dlerror over LoadLibraryA/GetProcAddress. */
#ifdef _WIN32
#include <windows.h>
#define RTLD_NOW 0
#define RTLD_LOCAL 0
#define dlopen(path, flags) ((void *)LoadLibraryA(path))
#define dlsym(h, name) ((void *)GetProcAddress((HMODULE)(h), (name)))
#define dlclose(h) FreeLibrary((HMODULE)(h))
static const char *dlerror(void) { static char b[64]; snprintf(b, sizeof b, "Windows error %lu", (unsigned long)GetLastError()); return b; }
#else
#include <dlfcn.h>
#endif

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Boolean;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static int n_error_lines = 0;
static char last[1024];

static void logger(void *env, const char *name, fmi2Status st, const char *cat, const char *fmt, ...) {
    (void)env;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(last, sizeof last, fmt, ap);
    va_end(ap);
    if (st == 3) n_error_lines++;
    printf("[%s %d %s] %s\n", name, st, cat, last);
}

#define LOAD(T, name) __typeof__(T) name = (__typeof__(T))dlsym(h, #name); if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }
#define CHECK(call) do { fmi2Status s_ = (call); if (s_ != 0) { fprintf(stderr, "%s -> %d\n", #call, s_); return 3; } } while (0)

static int run_script(void *h, const char *guid, const char *uri, const char *script);

int main(int argc, char **argv) {
    if (argc == 5) {
        void *h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
        if (!h) { fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror()); return 2; }
        int rc = run_script(h, argv[2], argv[3], argv[4]);
        dlclose(h);
        return rc;
    }
    if (argc < 4) { fprintf(stderr, "usage: %s lib.so guid resource-uri\n", argv[0]); return 1; }
    void *h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!h) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 2; }
    LOAD(const char *(*)(void), fmi2GetVersion);
    LOAD(const char *(*)(void), fmi2GetTypesPlatform);
    LOAD(fmi2Component (*)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean), fmi2Instantiate);
    LOAD(void (*)(fmi2Component), fmi2FreeInstance);
    LOAD(fmi2Status (*)(fmi2Component, fmi2Boolean, double, double, fmi2Boolean, double), fmi2SetupExperiment);
    LOAD(fmi2Status (*)(fmi2Component), fmi2EnterInitializationMode);
    LOAD(fmi2Status (*)(fmi2Component), fmi2ExitInitializationMode);
    LOAD(fmi2Status (*)(fmi2Component), fmi2Terminate);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, double *), fmi2GetReal);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, const double *), fmi2SetReal);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, int *), fmi2GetInteger);
    LOAD(fmi2Status (*)(fmi2Component, double, double, fmi2Boolean), fmi2DoStep);

    if (strcmp(fmi2GetVersion(), "2.0") || strcmp(fmi2GetTypesPlatform(), "default")) return 4;
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    if (fmi2Instantiate("c", 1, "{wrong}", argv[3], &cb, 0, 1) != NULL) { fprintf(stderr, "wrong GUID accepted\n"); return 5; }
    fmi2Component c = fmi2Instantiate("c", 1, argv[2], argv[3], &cb, 0, 1);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 5; }
    CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 10.0));
    CHECK(fmi2EnterInitializationMode(c));
    /* error-free IMU: VRs 100..104, 110..113 are the sigmas, 124 encoder noise */
    const fmi2ValueReference zero_vr[] = {100, 101, 102, 103, 104, 110, 111, 112, 113, 124};
    const double zeros[10] = {0};
    CHECK(fmi2SetReal(c, zero_vr, 10, zeros));
    CHECK(fmi2ExitInitializationMode(c));
    for (int k = 0; k < 10; k++) CHECK(fmi2DoStep(c, k * 1.0, 1.0, 1));
    const fmi2ValueReference out_vr[] = {200, 212, 226}; /* ins.latitude, error.radial, truth.tracking_error */
    double out[3];
    CHECK(fmi2GetReal(c, out_vr, 3, out));
    printf("ins.latitude=%.9f error.radial=%.3e tracking=%.3e\n", out[0], out[1], out[2]);
    if (fabs(out[0] - 30.3947) > 1e-6 || out[1] > 1e-3 || out[2] > 1e-6) return 6;
    const fmi2ValueReference pos_vr[] = {222};
    int pos = -1;
    CHECK(fmi2GetInteger(c, pos_vr, 1, &pos));
    /* error path: past the stop time */
    if (fmi2DoStep(c, 10.0, 1.0, 1) != 3 || !strstr(last, "fmi2DoStep: currentCommunicationPoint + communicationStepSize expected <= stopTime")) return 7;
    if (fmi2Terminate(c) != 3) return 8; /* Error state: terminate is not allowed */
    fmi2FreeInstance(c);
    dlclose(h);
    printf("c_master OK (%d error lines, turntable.position=%d)\n", n_error_lines, pos);
    return 0;
}

/* ---------------------------------------------------------------- script mode (any FMU) */

#define MAX_OUT 512
#define MAX_ARG 256

static int run_script(void *h, const char *guid, const char *uri, const char *script) {
    LOAD(const char *(*)(void), fmi2GetVersion);
    LOAD(const char *(*)(void), fmi2GetTypesPlatform);
    LOAD(fmi2Component (*)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean), fmi2Instantiate);
    LOAD(void (*)(fmi2Component), fmi2FreeInstance);
    LOAD(fmi2Status (*)(fmi2Component, fmi2Boolean, double, double, fmi2Boolean, double), fmi2SetupExperiment);
    LOAD(fmi2Status (*)(fmi2Component), fmi2EnterInitializationMode);
    LOAD(fmi2Status (*)(fmi2Component), fmi2ExitInitializationMode);
    LOAD(fmi2Status (*)(fmi2Component), fmi2Terminate);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, double *), fmi2GetReal);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, int *), fmi2GetInteger);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *), fmi2GetBoolean);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, const double *), fmi2SetReal);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, const int *), fmi2SetInteger);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Boolean *), fmi2SetBoolean);
    LOAD(fmi2Status (*)(fmi2Component, const fmi2ValueReference *, size_t, const int *, const double *), fmi2SetRealInputDerivatives);
    LOAD(fmi2Status (*)(fmi2Component, double, double, fmi2Boolean), fmi2DoStep);

    if (strcmp(fmi2GetVersion(), "2.0") || strcmp(fmi2GetTypesPlatform(), "default")) { fprintf(stderr, "version/types platform\n"); return 4; }
    fmi2CallbackFunctions cb = {logger, calloc, free, NULL, NULL};
    if (fmi2Instantiate("c", 1, "{wrong}", uri, &cb, 0, 1) != NULL) { fprintf(stderr, "wrong GUID accepted\n"); return 5; }
    fmi2Component c = fmi2Instantiate("c", 1, guid, uri, &cb, 0, 1);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 5; }

    FILE *f = fopen(script, "r");
    if (!f) { fprintf(stderr, "cannot open %s\n", script); return 1; }
    char kind[MAX_OUT];
    fmi2ValueReference out_vr[MAX_OUT];
    int n_out = 0, lineno = 0;
    static char line[65536];
    while (fgets(line, sizeof line, f)) {
        lineno++;
        char *tok = strtok(line, " \t\r\n");
        if (!tok || tok[0] == '#') continue;
        if (!strcmp(tok, "setup")) {
            double t0 = atof(strtok(NULL, " \t\r\n")), t1 = atof(strtok(NULL, " \t\r\n"));
            CHECK(fmi2SetupExperiment(c, 0, 0.0, t0, 1, t1));
        } else if (!strcmp(tok, "enter")) {
            CHECK(fmi2EnterInitializationMode(c));
        } else if (!strcmp(tok, "exit")) {
            CHECK(fmi2ExitInitializationMode(c));
        } else if (!strcmp(tok, "out")) {
            const char *k = strtok(NULL, " \t\r\n"), *v = strtok(NULL, " \t\r\n");
            if (!k || !v || n_out == MAX_OUT) { fprintf(stderr, "line %d: bad out\n", lineno); return 1; }
            kind[n_out] = k[0];
            out_vr[n_out++] = (fmi2ValueReference)strtoul(v, NULL, 10);
        } else if (!strcmp(tok, "step")) {
            double t = atof(strtok(NULL, " \t\r\n")), dt = atof(strtok(NULL, " \t\r\n"));
            CHECK(fmi2DoStep(c, t, dt, 1));
            printf("= %.17g", t + dt);
            for (int k = 0; k < n_out; k++) {
                if (kind[k] == 'r') {
                    double x; uint64_t bits;
                    CHECK(fmi2GetReal(c, &out_vr[k], 1, &x));
                    memcpy(&bits, &x, sizeof bits);
                    printf(" %016" PRIx64, bits);
                } else if (kind[k] == 'i') {
                    int x; CHECK(fmi2GetInteger(c, &out_vr[k], 1, &x)); printf(" %d", x);
                } else {
                    fmi2Boolean x; CHECK(fmi2GetBoolean(c, &out_vr[k], 1, &x)); printf(" %d", x);
                }
            }
            printf("\n");
        } else if (strchr("ribd", tok[0]) && tok[1] == 0) {
            fmi2ValueReference vr[MAX_ARG];
            double xr[MAX_ARG];
            int xi[MAX_ARG], order[MAX_ARG];
            size_t n = 0;
            char *a, *b;
            while ((a = strtok(NULL, " \t\r\n")) && (b = strtok(NULL, " \t\r\n")) && n < MAX_ARG) {
                vr[n] = (fmi2ValueReference)strtoul(a, NULL, 10);
                if (b[0] == 'x') { /* exact: the IEEE-754 bits in hex */
                    uint64_t bits = strtoull(b + 1, NULL, 16);
                    memcpy(&xr[n], &bits, sizeof bits);
                } else {
                    xr[n] = strtod(b, NULL);
                }
                xi[n] = atoi(b);
                order[n] = 1;
                n++;
            }
            fmi2Status s = tok[0] == 'r' ? fmi2SetReal(c, vr, n, xr)
                         : tok[0] == 'i' ? fmi2SetInteger(c, vr, n, xi)
                         : tok[0] == 'b' ? fmi2SetBoolean(c, vr, n, xi)
                         : fmi2SetRealInputDerivatives(c, vr, n, order, xr);
            if (s != 0) { fprintf(stderr, "line %d: set %s -> %d\n", lineno, tok, s); return 3; }
        } else {
            fprintf(stderr, "line %d: unknown command %s\n", lineno, tok);
            return 1;
        }
    }
    fclose(f);
    CHECK(fmi2Terminate(c));
    const fmi2ValueReference bad = 0xfffffff0u;
    double x;
    int before = n_error_lines;
    if (fmi2GetReal(c, &bad, 1, &x) != 3 || n_error_lines != before + 1) { fprintf(stderr, "unknown VR not refused with a log line\n"); return 7; }
    fmi2FreeInstance(c);
    printf("c_master script OK (%d error lines)\n", n_error_lines);
    return 0;
}
