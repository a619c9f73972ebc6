/* Minimal FMI 3.0 Co-Simulation master, for Linux (dlopen) and Windows (LoadLibraryA,
 * cross-compiled with MinGW-w64 and run under Wine by tests/python/test_platforms.py). The
 * FMI 3.0 twin of c_master.c's script mode. Hand-written FMI types (no FMI headers needed):
 * fmi3Boolean and fmi3Clock are C bool, fmi3Status an int-sized enum. Exit 0 on success.
 *
 *   c_master3 <lib> <instantiationToken> <resourcePath> <script>
 *       checks fmi3GetVersion, that a wrong token is refused (NULL with a log line) and that
 *       Model Exchange is refused, then runs the script, one FMI call per line (values and VRs
 *       from the modelDescription, written by the test):
 *         setup T0 TSTOP          start and stop time of fmi3EnterInitializationMode
 *         enter | exit            fmi3EnterInitializationMode / fmi3ExitInitializationMode
 *         r VR X [VR X]...        fmi3SetFloat64 (likewise i: Int32, b: Boolean); a value written
 *                                 xHHHHHHHHHHHHHHHH is its IEEE-754 bits (exact everywhere)
 *         out r|i|b VR            add an output to the printed row
 *         step T H                fmi3DoStep(T, H) (its out-arguments checked: no event, no
 *                                 termination, no early return, lastSuccessfulTime = T + H), then
 *                                 print "= T+H" and the outputs: Float64 as the 16 hex digits of
 *                                 their IEEE-754 bits (exact), others decimal
 *       and at its end fmi3Terminate, a fmi3GetFloat64 of an unknown VR (must be fmi3Error with
 *       a log line), the independent variable time (must be the last T + H) and
 *       fmi3FreeInstance. */
#ifdef _WIN32
#define __USE_MINGW_ANSI_STDIO 1 /* C99 printf in MinGW */
#endif
#include <inttypes.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

typedef void *fmi3Instance;
typedef uint32_t fmi3ValueReference;
typedef int fmi3Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */
typedef void (*fmi3LogMessageCallback)(void *, fmi3Status, const char *, const char *);
typedef void (*fmi3IntermediateUpdateCallback)(void *, double, bool, bool, bool, bool, bool *, double *);

static int n_error_lines = 0;

static void logger(void *env, fmi3Status st, const char *cat, const char *msg) {
    (void)env;
    if (st == 3) n_error_lines++;
    printf("[%d %s] %s\n", st, cat, msg);
}

#define LOAD(T, name) __typeof__(T) name = (__typeof__(T))dlsym(h, #name); if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }
#define CHECK(call) do { fmi3Status s_ = (call); if (s_ != 0) { fprintf(stderr, "%s -> %d\n", #call, s_); return 3; } } while (0)

#define MAX_OUT 512
#define MAX_ARG 256

static int run_script(void *h, const char *token, const char *resources, const char *script) {
    LOAD(const char *(*)(void), fmi3GetVersion);
    LOAD(fmi3Instance (*)(const char *, const char *, const char *, bool, bool, bool, bool, const fmi3ValueReference *, size_t, void *, fmi3LogMessageCallback, fmi3IntermediateUpdateCallback), fmi3InstantiateCoSimulation);
    LOAD(fmi3Instance (*)(const char *, const char *, const char *, bool, bool, void *, fmi3LogMessageCallback), fmi3InstantiateModelExchange);
    LOAD(void (*)(fmi3Instance), fmi3FreeInstance);
    LOAD(fmi3Status (*)(fmi3Instance, bool, double, double, bool, double), fmi3EnterInitializationMode);
    LOAD(fmi3Status (*)(fmi3Instance), fmi3ExitInitializationMode);
    LOAD(fmi3Status (*)(fmi3Instance), fmi3Terminate);
    LOAD(fmi3Status (*)(fmi3Instance, const fmi3ValueReference *, size_t, double *, size_t), fmi3GetFloat64);
    LOAD(fmi3Status (*)(fmi3Instance, const fmi3ValueReference *, size_t, int32_t *, size_t), fmi3GetInt32);
    LOAD(fmi3Status (*)(fmi3Instance, const fmi3ValueReference *, size_t, bool *, size_t), fmi3GetBoolean);
    LOAD(fmi3Status (*)(fmi3Instance, const fmi3ValueReference *, size_t, const double *, size_t), fmi3SetFloat64);
    LOAD(fmi3Status (*)(fmi3Instance, const fmi3ValueReference *, size_t, const int32_t *, size_t), fmi3SetInt32);
    LOAD(fmi3Status (*)(fmi3Instance, const fmi3ValueReference *, size_t, const bool *, size_t), fmi3SetBoolean);
    LOAD(fmi3Status (*)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *), fmi3DoStep);
    LOAD(fmi3Status (*)(fmi3Instance, bool, size_t, const char *const *), fmi3SetDebugLogging);

    if (strcmp(fmi3GetVersion(), "3.0")) { fprintf(stderr, "version\n"); return 4; }
    int before = n_error_lines;
    if (fmi3InstantiateCoSimulation("c", "{wrong}", resources, false, true, false, false, NULL, 0, NULL, logger, NULL) != NULL || n_error_lines != before + 1) {
        fprintf(stderr, "wrong instantiationToken accepted or not logged\n");
        return 5;
    }
    if (fmi3InstantiateModelExchange("c", token, resources, false, true, NULL, logger) != NULL) { fprintf(stderr, "Model Exchange accepted\n"); return 5; }
    fmi3Instance c = fmi3InstantiateCoSimulation("c", token, resources, false, true, false, false, NULL, 0, NULL, logger, NULL);
    if (!c) { fprintf(stderr, "instantiate failed\n"); return 5; }
    const char *calls[] = {"logCalls"}; /* loggingOn = true switches every category on */
    CHECK(fmi3SetDebugLogging(c, false, 1, calls));

    FILE *f = fopen(script, "r");
    if (!f) { fprintf(stderr, "cannot open %s\n", script); return 1; }
    char kind[MAX_OUT];
    fmi3ValueReference out_vr[MAX_OUT];
    int n_out = 0, lineno = 0;
    double t0 = 0.0, t1 = 0.0, last_time = 0.0;
    static char line[65536];
    while (fgets(line, sizeof line, f)) {
        lineno++;
        char *tok = strtok(line, " \t\r\n");
        if (!tok || tok[0] == '#') continue;
        if (!strcmp(tok, "setup")) {
            t0 = atof(strtok(NULL, " \t\r\n"));
            t1 = atof(strtok(NULL, " \t\r\n"));
        } else if (!strcmp(tok, "enter")) {
            CHECK(fmi3EnterInitializationMode(c, false, 0.0, t0, true, t1));
        } else if (!strcmp(tok, "exit")) {
            CHECK(fmi3ExitInitializationMode(c));
        } else if (!strcmp(tok, "out")) {
            const char *k = strtok(NULL, " \t\r\n"), *v = strtok(NULL, " \t\r\n");
            if (!k || !v || n_out == MAX_OUT) { fprintf(stderr, "line %d: bad out\n", lineno); return 1; }
            kind[n_out] = k[0];
            out_vr[n_out++] = (fmi3ValueReference)strtoul(v, NULL, 10);
        } else if (!strcmp(tok, "step")) {
            double t = atof(strtok(NULL, " \t\r\n")), dt = atof(strtok(NULL, " \t\r\n"));
            bool event = true, term = true, early = true;
            double last = -1.0;
            CHECK(fmi3DoStep(c, t, dt, true, &event, &term, &early, &last));
            if (event || term || early || last != t + dt) { fprintf(stderr, "line %d: out-arguments %d %d %d %.17g\n", lineno, event, term, early, last); return 6; }
            last_time = last;
            printf("= %.17g", t + dt);
            for (int k = 0; k < n_out; k++) {
                if (kind[k] == 'r') {
                    double x; uint64_t bits;
                    CHECK(fmi3GetFloat64(c, &out_vr[k], 1, &x, 1));
                    memcpy(&bits, &x, sizeof bits);
                    printf(" %016" PRIx64, bits);
                } else if (kind[k] == 'i') {
                    int32_t x; CHECK(fmi3GetInt32(c, &out_vr[k], 1, &x, 1)); printf(" %d", (int)x);
                } else {
                    bool x; CHECK(fmi3GetBoolean(c, &out_vr[k], 1, &x, 1)); printf(" %d", (int)x);
                }
            }
            printf("\n");
        } else if (strchr("rib", tok[0]) && tok[1] == 0) {
            fmi3ValueReference vr[MAX_ARG];
            double xr[MAX_ARG];
            int32_t xi[MAX_ARG];
            bool xb[MAX_ARG];
            size_t n = 0;
            char *a, *b;
            while ((a = strtok(NULL, " \t\r\n")) && (b = strtok(NULL, " \t\r\n")) && n < MAX_ARG) {
                vr[n] = (fmi3ValueReference)strtoul(a, NULL, 10);
                if (b[0] == 'x') {
                    uint64_t bits = strtoull(b + 1, NULL, 16);
                    memcpy(&xr[n], &bits, sizeof bits);
                } else {
                    xr[n] = strtod(b, NULL);
                }
                xi[n] = atoi(b);
                xb[n] = atoi(b) != 0;
                n++;
            }
            fmi3Status s = tok[0] == 'r' ? fmi3SetFloat64(c, vr, n, xr, n)
                         : tok[0] == 'i' ? fmi3SetInt32(c, vr, n, xi, n)
                         : fmi3SetBoolean(c, vr, n, xb, n);
            if (s != 0) { fprintf(stderr, "line %d: set %s -> %d\n", lineno, tok, s); return 3; }
        } else {
            fprintf(stderr, "line %d: unknown command %s\n", lineno, tok);
            return 1;
        }
    }
    fclose(f);
    CHECK(fmi3Terminate(c));
    const fmi3ValueReference time_vr = 1000, bad = 0xfffffff0u;
    double x;
    CHECK(fmi3GetFloat64(c, &time_vr, 1, &x, 1));
    if (x != last_time) { fprintf(stderr, "time %.17g expected %.17g\n", x, last_time); return 7; }
    before = n_error_lines;
    if (fmi3GetFloat64(c, &bad, 1, &x, 1) != 3 || n_error_lines != before + 1) { fprintf(stderr, "unknown VR not refused with a log line\n"); return 7; }
    fmi3FreeInstance(c);
    printf("c_master3 script OK (%d error lines)\n", n_error_lines);
    return 0;
}

int main(int argc, char **argv) {
    if (argc != 5) { fprintf(stderr, "usage: %s lib token resource-path script\n", argv[0]); return 1; }
    void *h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!h) { fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror()); return 2; }
    int rc = run_script(h, argv[2], argv[3], argv[4]);
    dlclose(h);
    return rc;
}
