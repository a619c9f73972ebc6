/* Loads and unloads an FMI 2.0 CS binary again and again, as a Monte Carlo that reloads the FMU
 * does: per cycle dlopen, fmi2Instantiate, fmi2SetupExperiment, fmi2Enter/ExitInitializationMode,
 * one fmi2DoStep, fmi2GetReal of value reference 0, fmi2Terminate, fmi2FreeInstance, dlclose.
 * Linux only (it reads VmRSS from /proc/self/status).
 *
 *   c_reload <lib> <guid> <resource-uri> <warm-up cycles> <cycles>
 *
 * Prints "rss_kb warm=<after the warm-up> end=<after all cycles>"; exit 0 if every call
 * returned fmi2OK. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi2Component;
typedef int fmi2Status;
typedef struct {
    void (*logger)(void *, const char *, fmi2Status, const char *, const char *, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *name, fmi2Status st, const char *cat, const char *fmt, ...) {
    (void)env; (void)name; (void)st; (void)cat; (void)fmt;
}

static long rss_kb(void) {
    FILE *f = fopen("/proc/self/status", "r");
    char line[256];
    long kb = -1;
    if (!f) return -1;
    while (fgets(line, sizeof line, f))
        if (strncmp(line, "VmRSS:", 6) == 0) kb = atol(line + 6);
    fclose(f);
    return kb;
}

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *, int, int);
typedef void (*Free)(fmi2Component);
typedef fmi2Status (*Setup)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*Call)(fmi2Component);
typedef fmi2Status (*Step)(fmi2Component, double, double, int);
typedef fmi2Status (*GetReal)(fmi2Component, const unsigned int *, size_t, double *);

#define SYM(T, name) T name = (T)dlsym(h, #name); if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; }
#define OK(call) do { fmi2Status s_ = (call); if (s_ != 0) { fprintf(stderr, "cycle %d: %s -> %d\n", i, #call, s_); return 3; } } while (0)

int main(int argc, char **argv) {
    if (argc != 6) { fprintf(stderr, "usage: c_reload lib guid uri warmup cycles\n"); return 1; }
    int warm = atoi(argv[4]), n = atoi(argv[5]);
    long rss_warm = -1;
    fmi2CallbackFunctions cb = { logger, calloc, free, NULL, NULL };
    for (int i = 0; i < warm + n; i++) {
        void *h = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
        if (!h) { fprintf(stderr, "dlopen %s: %s\n", argv[1], dlerror()); return 2; }
        SYM(Instantiate, fmi2Instantiate)
        SYM(Free, fmi2FreeInstance)
        SYM(Setup, fmi2SetupExperiment)
        SYM(Call, fmi2EnterInitializationMode)
        SYM(Call, fmi2ExitInitializationMode)
        SYM(Step, fmi2DoStep)
        SYM(GetReal, fmi2GetReal)
        SYM(Call, fmi2Terminate)
        fmi2Component c = fmi2Instantiate("reload", 1, argv[2], argv[3], &cb, 0, 0);
        if (!c) { fprintf(stderr, "cycle %d: fmi2Instantiate returned NULL\n", i); return 3; }
        unsigned int vr = 0;
        double x;
        OK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 10.0));
        OK(fmi2EnterInitializationMode(c));
        OK(fmi2ExitInitializationMode(c));
        OK(fmi2DoStep(c, 0.0, 1.0, 1));
        OK(fmi2GetReal(c, &vr, 1, &x));
        OK(fmi2Terminate(c));
        fmi2FreeInstance(c);
        if (dlclose(h) != 0) { fprintf(stderr, "dlclose: %s\n", dlerror()); return 2; }
        if (i + 1 == warm) rss_warm = rss_kb();
    }
    printf("rss_kb warm=%ld end=%ld\n", rss_warm, rss_kb());
    return 0;
}
