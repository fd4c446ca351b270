// LD_PRELOAD shim: logs every LLVM module gallivm creates (one per llvmpipe/draw variant
// compiled: fragment shader, setup, vertex/geometry shader, sampler functions...), in ms since
// glfwCreateWindow returned (the frame log's origin, within microseconds), to $JITLOG.
#define _GNU_SOURCE
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
static FILE* f;
static double t0 = -1;
static pthread_mutex_t mu = PTHREAD_MUTEX_INITIALIZER;
static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}
static void out(const char* what) {
    pthread_mutex_lock(&mu);
    if (!f) {
        const char* p = getenv("JITLOG");
        f = fopen(p ? p : "/tmp/jit.log", "w");
    }
    if (f) {
        fprintf(f, "%.3f\t%s\n", t0 < 0 ? -1.0 : now() - t0, what ? what : "?");
        fflush(f);
    }
    pthread_mutex_unlock(&mu);
}
void* glfwCreateWindow(int w, int h, const char* t, void* m, void* s) {
    static void* (*real)(int, int, const char*, void*, void*);
    if (!real) real = dlsym(RTLD_NEXT, "glfwCreateWindow");
    void* r = real(w, h, t, m, s);
    t0 = now();
    return r;
}
void* LLVMModuleCreateWithNameInContext(const char* name, void* c) {
    static void* (*real)(const char*, void*);
    if (!real) {
        void* lib = dlopen("libLLVM-15.so.1", RTLD_NOLOAD | RTLD_LAZY);
        if (!lib) lib = dlopen("libLLVM-15.so", RTLD_NOLOAD | RTLD_LAZY);
        if (lib) real = dlsym(lib, "LLVMModuleCreateWithNameInContext");
    }
    if (!real) abort();
    out(name);
    return real(name, c);
}
