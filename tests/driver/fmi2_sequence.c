/* One fixed FMI 2.0 Co-Simulation call sequence on a packaged GearTrain binary, printing every output bit for bit.
 *
 * Built natively (gcc) for binaries/linux64/GearTrain.so and with mingw for binaries/win64/GearTrain.dll (run under
 * wine); tests/python/test_platforms.py runs both and requires identical output. The sequence: instantiate with
 * the given resource URI, set up (tolerance 1e-6), initialise, `steps` steps of `h`, with Omega raised at the
 * midpoint, an FMU state taken there and the second half stepped twice (once more after restoring the state);
 * after every step each output VR is printed as the hex bits of its double and as %.17g.
 *
 * usage: fmi2_sequence LIBRARY GUID RESOURCE_URI STEPS H OUTPUT_VR...
 */
#include <inttypes.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library_t;
static library_t open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library_t lib, const char *name) { return (void *)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *library_t;
static library_t open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library_t lib, const char *name) { return dlsym(lib, name); }
#endif

typedef void *fmi2Component;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */
typedef void (*fmi2CallbackLogger)(void *, const char *, fmi2Status, const char *, const char *, ...);
typedef struct {
    fmi2CallbackLogger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, fmi2Status);
    void *componentEnvironment;
} fmi2CallbackFunctions;

static void logger(void *env, const char *instance, fmi2Status status, const char *category, const char *message,
                   ...) {
    (void)env;
    (void)instance;
    va_list args;
    va_start(args, message);
    fprintf(stderr, "[%d %s] ", status, category);
    vfprintf(stderr, message, args);
    fputc('\n', stderr);
    va_end(args);
}

static void *need(library_t lib, const char *name) {
    void *f = symbol(lib, name);
    if (!f) {
        fprintf(stderr, "missing export %s\n", name);
        exit(2);
    }
    return f;
}

#define CHECK(call)                                                                                                 \
    do {                                                                                                            \
        fmi2Status s_ = (call);                                                                                     \
        if (s_ > 1) {                                                                                               \
            fprintf(stderr, "%s returned %d\n", #call, s_);                                                         \
            exit(3);                                                                                                \
        }                                                                                                           \
    } while (0)

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *, const fmi2CallbackFunctions *,
                                     int, int);
typedef fmi2Status (*SetupExperiment)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*OneArg)(fmi2Component);
typedef fmi2Status (*Reals)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*SetReals)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);
typedef fmi2Status (*StateFn)(fmi2Component, fmi2FMUstate *);
typedef fmi2Status (*SetState)(fmi2Component, fmi2FMUstate);
typedef void (*FreeInstance)(fmi2Component);

static void print_outputs(Reals get, fmi2Component c, double t, const fmi2ValueReference *vr, size_t n,
                          double *values) {
    CHECK(get(c, vr, n, values));
    uint64_t bits;
    memcpy(&bits, &t, sizeof bits);
    printf("t=%016" PRIx64, bits);
    for (size_t i = 0; i < n; i++) {
        memcpy(&bits, &values[i], sizeof bits);
        printf(" %016" PRIx64, bits);
    }
    printf(" |");
    for (size_t i = 0; i < n; i++) printf(" %.17g", values[i]);
    printf("\n");
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: %s LIBRARY GUID RESOURCE_URI STEPS H OUTPUT_VR...\n", argv[0]);
        return 1;
    }
    library_t lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "cannot load %s\n", argv[1]);
        return 2;
    }
    Instantiate instantiate = (Instantiate)need(lib, "fmi2Instantiate");
    SetupExperiment setup = (SetupExperiment)need(lib, "fmi2SetupExperiment");
    OneArg enter_init = (OneArg)need(lib, "fmi2EnterInitializationMode");
    OneArg exit_init = (OneArg)need(lib, "fmi2ExitInitializationMode");
    OneArg terminate = (OneArg)need(lib, "fmi2Terminate");
    Reals get_real = (Reals)need(lib, "fmi2GetReal");
    SetReals set_real = (SetReals)need(lib, "fmi2SetReal");
    DoStep do_step = (DoStep)need(lib, "fmi2DoStep");
    StateFn get_state = (StateFn)need(lib, "fmi2GetFMUstate");
    SetState set_state = (SetState)need(lib, "fmi2SetFMUstate");
    StateFn free_state = (StateFn)need(lib, "fmi2FreeFMUstate");
    FreeInstance free_instance = (FreeInstance)need(lib, "fmi2FreeInstance");

    int steps = atoi(argv[4]);
    double h = strtod(argv[5], NULL);
    size_t n = (size_t)(argc - 6);
    fmi2ValueReference *vr = calloc(n, sizeof *vr);
    double *values = calloc(n, sizeof *values);
    for (size_t i = 0; i < n; i++) vr[i] = (fmi2ValueReference)strtoul(argv[6 + i], NULL, 10);

    fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};
    fmi2Component c = instantiate("sequence", 1 /* fmi2CoSimulation */, argv[2], argv[3], &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 3;
    }
    double stop = steps * h;
    CHECK(setup(c, 1, 1e-6, 0.0, 1, stop));
    CHECK(enter_init(c));
    CHECK(exit_init(c));

    const fmi2ValueReference omega_vr = 3; /* the input Omega */
    double omega;
    CHECK(get_real(c, &omega_vr, 1, &omega));
    int half = steps / 2;
    double t = 0.0;
    fmi2FMUstate state = NULL;
    for (int i = 0; i < steps; i++) {
        if (i == half) {
            double raised = 1.5 * omega;
            CHECK(set_real(c, &omega_vr, 1, &raised));
            CHECK(get_state(c, &state));
        }
        t = i * h;
        CHECK(do_step(c, t, h, 1));
        print_outputs(get_real, c, t + h, vr, n, values);
    }
    /* The second half again from the saved state: must repeat the lines above. */
    printf("restored\n");
    CHECK(set_state(c, state));
    for (int i = half; i < steps; i++) {
        t = i * h;
        CHECK(do_step(c, t, h, 1));
        print_outputs(get_real, c, t + h, vr, n, values);
    }
    CHECK(free_state(c, &state));
    CHECK(terminate(c));
    free_instance(c);
    free(vr);
    free(values);
    return 0;
}
