/* A minimal FMI 2.0 Co-Simulation master, for running an FMU binary where fmpy cannot: the win64
 * DLL under Wine (cross-compiled with mingw-w64), and the same source compiled natively against
 * the linux64 library, so that both runs go through the same calls.
 *
 *   fmi_master LIBRARY GUID RESOURCE_URI INPUTS_CSV OUTPUTS_CSV IN_VRS OUT_VRS
 *
 * INPUTS_CSV: a header line, then rows "time,u1,u2,..." (the inputs at the start of each step,
 * held over it, as the reference traces define them). IN_VRS and OUT_VRS are comma-separated
 * value references. Before each step from row k to row k+1 the inputs of row k are set; after it
 * the outputs are written to OUTPUTS_CSV as "time,y1,y2,..." with 17 significant digits, so the
 * two runs can be compared to the last bit. Exit code 0 on success; any FMI status above
 * fmi2Warning stops the run with a message on stderr and exit code 2 (bad usage: 1).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE library;
static library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(library l, const char *name) { return (void *)GetProcAddress(l, name); }
static void close_library(library l) { FreeLibrary(l); }
#else
#include <dlfcn.h>
typedef void *library;
static library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(library l, const char *name) { return dlsym(l, name); }
static void close_library(library l) { dlclose(l); }
#endif

/* The few declarations of fmi2Functions.h this master needs (the ABI is fixed by the standard). */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

typedef fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String,
                                     const fmi2CallbackFunctions *, fmi2Boolean, fmi2Boolean);
typedef void (*FreeInstance)(fmi2Component);
typedef fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
typedef fmi2Status (*Simple)(fmi2Component);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference[], size_t, const fmi2Real[]);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference[], size_t, fmi2Real[]);
typedef fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%d] %s %s: ", (int)status, name ? name : "?", category ? category : "?");
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

static void *must(library l, const char *name) {
    void *f = symbol(l, name);
    if (!f) {
        fprintf(stderr, "fmi_master: the library does not export %s\n", name);
        exit(2);
    }
    return f;
}

static void check(fmi2Status s, const char *call, double t) {
    if (s > fmi2Warning) {
        fprintf(stderr, "fmi_master: %s returned status %d at t = %.17g\n", call, (int)s, t);
        exit(2);
    }
}

/* Comma-separated unsigned integers into vrs (at most max); returns the count. */
static size_t parse_vrs(const char *text, fmi2ValueReference *vrs, size_t max) {
    size_t n = 0;
    const char *p = text;
    while (*p && n < max) {
        char *end;
        unsigned long v = strtoul(p, &end, 10);
        if (end == p) break;
        vrs[n++] = (fmi2ValueReference)v;
        p = *end == ',' ? end + 1 : end;
    }
    return n;
}

#define MAX_VARS 1024
#define LINE 4096

int main(int argc, char **argv) {
    fmi2ValueReference in_vr[MAX_VARS], out_vr[MAX_VARS];
    fmi2Real u[MAX_VARS], y[MAX_VARS], next_u[MAX_VARS];
    char line[LINE];
    size_t n_in, n_out, i;
    double t, t_next;
    long rows = 0;
    library lib;
    fmi2Component c;
    FILE *in, *out;
    fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

    if (argc != 8) {
        fprintf(stderr, "usage: fmi_master LIBRARY GUID RESOURCE_URI INPUTS_CSV OUTPUTS_CSV IN_VRS OUT_VRS\n");
        return 1;
    }
    n_in = parse_vrs(argv[6], in_vr, MAX_VARS);
    n_out = parse_vrs(argv[7], out_vr, MAX_VARS);
    if (n_out == 0) {
        fprintf(stderr, "fmi_master: no output value references in \"%s\"\n", argv[7]);
        return 1;
    }
    lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "fmi_master: cannot load %s\n", argv[1]);
        return 2;
    }
    in = fopen(argv[4], "r");
    out = fopen(argv[5], "w");
    if (!in || !out) {
        fprintf(stderr, "fmi_master: cannot open %s or %s\n", argv[4], argv[5]);
        return 1;
    }

    {
        Instantiate instantiate = (Instantiate)must(lib, "fmi2Instantiate");
        FreeInstance free_instance = (FreeInstance)must(lib, "fmi2FreeInstance");
        SetupExperiment setup = (SetupExperiment)must(lib, "fmi2SetupExperiment");
        Simple enter = (Simple)must(lib, "fmi2EnterInitializationMode");
        Simple exit_init = (Simple)must(lib, "fmi2ExitInitializationMode");
        Simple terminate = (Simple)must(lib, "fmi2Terminate");
        SetReal set_real = (SetReal)must(lib, "fmi2SetReal");
        GetReal get_real = (GetReal)must(lib, "fmi2GetReal");
        DoStep do_step = (DoStep)must(lib, "fmi2DoStep");

        c = instantiate("master", fmi2CoSimulation, argv[2], argv[3], &callbacks, 0, 0);
        if (!c) {
            fprintf(stderr, "fmi_master: fmi2Instantiate failed\n");
            return 2;
        }
        if (!fgets(line, LINE, in)) { fprintf(stderr, "fmi_master: %s is empty\n", argv[4]); return 1; }
        if (!fgets(line, LINE, in)) { fprintf(stderr, "fmi_master: %s has no rows\n", argv[4]); return 1; }
        {
            char *p = line, *end;
            t = strtod(p, &end);
            for (i = 0; i < n_in; i++) { p = end + 1; u[i] = strtod(p, &end); }
        }
        check(setup(c, 0, 0.0, t, 0, 0.0), "fmi2SetupExperiment", t);
        check(enter(c), "fmi2EnterInitializationMode", t);
        check(set_real(c, in_vr, n_in, u), "fmi2SetReal", t);
        check(exit_init(c), "fmi2ExitInitializationMode", t);
        while (fgets(line, LINE, in)) {
            char *p = line, *end;
            t_next = strtod(p, &end);
            if (end == p) break;
            for (i = 0; i < n_in; i++) { p = end + 1; next_u[i] = strtod(p, &end); }
            check(set_real(c, in_vr, n_in, u), "fmi2SetReal", t);
            check(do_step(c, t, t_next - t, 1), "fmi2DoStep", t);
            check(get_real(c, out_vr, n_out, y), "fmi2GetReal", t_next);
            fprintf(out, "%.17g", t_next);
            for (i = 0; i < n_out; i++) fprintf(out, ",%.17g", y[i]);
            fputc('\n', out);
            memcpy(u, next_u, sizeof(u));
            t = t_next;
            rows++;
        }
        check(terminate(c), "fmi2Terminate", t);
        free_instance(c);
    }
    fclose(in);
    if (fclose(out) != 0) { fprintf(stderr, "fmi_master: cannot write %s\n", argv[5]); return 2; }
    close_library(lib);
    fprintf(stderr, "fmi_master: %ld steps\n", rows);
    return 0;
}
