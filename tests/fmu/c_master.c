/* Minimal FMI 2.0 CS master: dlopens DualAxisINS.so, runs a few steps of a
 * stationary vehicle, checks statuses and a few outputs, exercises one error
 * path. Usage: c_master <path/to/DualAxisINS.so> <guid> <resource-uri>
 * Exit 0 on success. Hand-written FMI types (no FMI headers needed). */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

int main(int argc, char **argv) {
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
