/* The golden default run through the FMI 3.0 C ABI of a packaged binary, printing every output bit for bit.
 *
 * Built natively (gcc) for binaries/x86_64-linux/GearTrain.so and with zig for aarch64 (run under qemu-aarch64,
 * binaries/aarch64-linux/GearTrain.so); tests/python/test_aarch64.py runs both and requires the same lines, equal
 * to tests/data/default_run.csv. The sequence is the one of tests/golden_default_run.rs: instantiate without
 * resources, enter initialization (no tolerance, start 0, stop STEPS * H), exit, STEPS steps from t_k = k H to
 * (k + 1) H, a row after every RECORD_EVERY-th step (and one at t = 0). A row is the time and then every element
 * of the requested outputs, doubles as the hex of their bits, enumerations (f = Float64, e = Int64) in decimal.
 *
 * usage: fmi3_golden LIBRARY TOKEN STEPS H RECORD_EVERY OUTPUT...   (OUTPUT = f:VR:N or e:VR:N, N elements)
 */
#include <dlfcn.h>
#include <inttypes.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void *fmi3Instance;
typedef uint32_t fmi3ValueReference;
typedef int fmi3Status; /* 0 OK, 1 Warning, 2 Discard, 3 Error, 4 Fatal */
typedef void (*fmi3LogMessageCallback)(void *, fmi3Status, const char *, const char *);
typedef fmi3Instance (*Instantiate)(const char *, const char *, const char *, bool, bool, bool, bool,
                                    const fmi3ValueReference *, size_t, void *, fmi3LogMessageCallback, void *);
typedef fmi3Status (*EnterInitializationMode)(fmi3Instance, bool, double, double, bool, double);
typedef fmi3Status (*OneArgument)(fmi3Instance);
typedef fmi3Status (*DoStep)(fmi3Instance, double, double, bool, bool *, bool *, bool *, double *);
typedef fmi3Status (*GetFloat64)(fmi3Instance, const fmi3ValueReference *, size_t, double *, size_t);
typedef fmi3Status (*GetInt64)(fmi3Instance, const fmi3ValueReference *, size_t, int64_t *, size_t);
typedef void (*FreeInstance)(fmi3Instance);

static void log_message(void *env, fmi3Status status, const char *category, const char *message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", status, category, message);
}

static void *need(void *lib, const char *name) {
    void *f = dlsym(lib, name);
    if (!f) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return f;
}

static void check(fmi3Status status, const char *what) {
    if (status != 0) {
        fprintf(stderr, "%s returned %d\n", what, status);
        exit(3);
    }
}

typedef struct {
    char type;
    fmi3ValueReference vr;
    size_t n;
} Output;

static void print_bits(double x) {
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    printf(" %016" PRIx64, bits);
}

static void row(fmi3Instance instance, GetFloat64 get_float64, GetInt64 get_int64, double t, const Output *outputs,
                int n_outputs) {
    print_bits(t);
    for (int i = 0; i < n_outputs; i++) {
        if (outputs[i].type == 'f') {
            double values[16];
            check(get_float64(instance, &outputs[i].vr, 1, values, outputs[i].n), "fmi3GetFloat64");
            for (size_t k = 0; k < outputs[i].n; k++) print_bits(values[k]);
        } else {
            int64_t values[16];
            check(get_int64(instance, &outputs[i].vr, 1, values, outputs[i].n), "fmi3GetInt64");
            for (size_t k = 0; k < outputs[i].n; k++) printf(" %" PRId64, values[k]);
        }
    }
    putchar('\n');
}

int main(int argc, char **argv) {
    if (argc < 7) {
        fprintf(stderr, "usage: fmi3_golden LIBRARY TOKEN STEPS H RECORD_EVERY OUTPUT...\n");
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "dlopen: %s\n", dlerror());
        return 2;
    }
    int steps = atoi(argv[3]);
    double h = strtod(argv[4], NULL);
    int every = atoi(argv[5]);
    int n_outputs = argc - 6;
    Output *outputs = calloc((size_t)n_outputs, sizeof *outputs);
    for (int i = 0; i < n_outputs; i++) {
        unsigned vr;
        size_t n;
        if (sscanf(argv[6 + i], "%c:%u:%zu", &outputs[i].type, &vr, &n) != 3 || n < 1 || n > 16) {
            fprintf(stderr, "bad output %s\n", argv[6 + i]);
            return 2;
        }
        outputs[i].vr = vr;
        outputs[i].n = n;
    }
    Instantiate instantiate = (Instantiate)need(lib, "fmi3InstantiateCoSimulation");
    EnterInitializationMode enter = (EnterInitializationMode)need(lib, "fmi3EnterInitializationMode");
    OneArgument exit_initialization = (OneArgument)need(lib, "fmi3ExitInitializationMode");
    OneArgument terminate = (OneArgument)need(lib, "fmi3Terminate");
    DoStep do_step = (DoStep)need(lib, "fmi3DoStep");
    GetFloat64 get_float64 = (GetFloat64)need(lib, "fmi3GetFloat64");
    GetInt64 get_int64 = (GetInt64)need(lib, "fmi3GetInt64");
    FreeInstance free_instance = (FreeInstance)need(lib, "fmi3FreeInstance");

    fmi3Instance instance =
        instantiate("golden", argv[2], NULL, false, false, false, false, NULL, 0, NULL, log_message, NULL);
    if (!instance) {
        fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n");
        return 3;
    }
    check(enter(instance, false, 0.0, 0.0, true, steps * h), "fmi3EnterInitializationMode");
    check(exit_initialization(instance), "fmi3ExitInitializationMode");
    row(instance, get_float64, get_int64, 0.0, outputs, n_outputs);
    for (int k = 0; k < steps; k++) {
        double t0 = k * h, t1 = (k + 1) * h, last;
        bool event, stop, early;
        check(do_step(instance, t0, t1 - t0, true, &event, &stop, &early, &last), "fmi3DoStep");
        if ((k + 1) % every == 0) row(instance, get_float64, get_int64, t1, outputs, n_outputs);
    }
    check(terminate(instance), "fmi3Terminate");
    free_instance(instance);
    free(outputs);
    return 0;
}
