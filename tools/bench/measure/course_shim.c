// LD_PRELOAD shim for tools/bench/measure/course_compare.sh: times presented frames of the course's
// OpenGL TP3 program (SDL2) and the moment either program's window opens.
//
//   gcc -O2 -shared -fPIC $(pkg-config --cflags sdl2) -o /tmp/course_shim.so
//       tools/bench/measure/course_shim.c -ldl    (one command line)
//
// Environment (all optional):
//   SHIM_LOG=FILE   where to write the log (default /tmp/course_shim.tsv)
//   SHIM_T0_NS=N    CLOCK_MONOTONIC ns of the process's start, as the launcher read it just
//                   before exec; times "since start" are relative to it (else to the shim's
//                   constructor)
//   SHIM_SIZE=WxH   course program: the size SDL_CreateWindow gets instead of its 900x600
//   SHIM_KEYS="m m m t p"  course program: SDL_KEYDOWN/SDL_KEYUP events pushed into SDL's
//                   queue right after the first presented frame, in order (single characters,
//                   as SDL keysyms: 'a'..'z', '0'..'9'; "-" alone means none); its own
//                   event loop hands them to FenetreTP::clavier as a key press would
//   SHIM_FRAMES=N   course program: after N presented frames, push SDL_QUIT (the program
//                   ends as if the window were closed); 0 or unset: never
//   SHIM_SHOT=FILE.ppm  course program: the back buffer of the last frame (SHIM_FRAMES), read
//                   with glReadPixels just before its swap, as a binary PPM (to check what
//                   the state draws)
//
// Log lines, tab-separated:
//   window <ms since start>          SDL_CreateWindow or glfwCreateWindow returned
//   frame  <n> <present_ms> <since_start_ms>
//                                    SDL_GL_SwapWindow returned for the n-th time (n from 1);
//                                    present_ms since the window opened, like tp3's frame log
// SDL_GL_SetSwapInterval is forced to 0 (unpaced, like tp3 --frames); on Mesa's swrast GLX
// under Xvfb the course's request for 1 fails anyway ("That operation is not supported").
#define _GNU_SOURCE
#include <SDL.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static FILE* logf_;
static double t0_ms = -1, win_ms = -1;
static long frames;

static double now_ms(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

static void out(const char* fmt, double a, double b, double c) {
    if (!logf_) {
        const char* p = getenv("SHIM_LOG");
        logf_ = fopen(p ? p : "/tmp/course_shim.tsv", "w");
        if (!logf_) return;
    }
    fprintf(logf_, fmt, a, b, c);
    fflush(logf_);
}

__attribute__((constructor)) static void init(void) {
    const char* t = getenv("SHIM_T0_NS");
    t0_ms = t ? strtod(t, NULL) / 1e6 : now_ms();
}

static void opened(void) {
    if (win_ms >= 0) return;
    win_ms = now_ms();
    out("window\t%.3f\n", win_ms - t0_ms, 0, 0);
}

SDL_Window* SDL_CreateWindow(const char* title, int x, int y, int w, int h, Uint32 flags) {
    static SDL_Window* (*real)(const char*, int, int, int, int, Uint32);
    if (!real) real = dlsym(RTLD_NEXT, "SDL_CreateWindow");
    const char* s = getenv("SHIM_SIZE");
    int sw, sh;
    if (s && sscanf(s, "%dx%d", &sw, &sh) == 2 && sw > 0 && sh > 0) {
        w = sw;
        h = sh;
    }
    SDL_Window* r = real(title, x, y, w, h, flags);
    opened();
    return r;
}

void* glfwCreateWindow(int w, int h, const char* t, void* m, void* s) {
    static void* (*real)(int, int, const char*, void*, void*);
    if (!real) real = dlsym(RTLD_NEXT, "glfwCreateWindow");
    void* r = real(w, h, t, m, s);
    opened();
    return r;
}

int SDL_GL_SetSwapInterval(int interval) {
    static int (*real)(int);
    if (!real) real = dlsym(RTLD_NEXT, "SDL_GL_SetSwapInterval");
    (void)interval;
    int r = real(0);
    if (r != 0) {  // swrast: "not supported"; the course program would print SDL_GetError()
        void (*clear)(void) = (void (*)(void))dlsym(RTLD_DEFAULT, "SDL_ClearError");
        if (clear) clear();
    }
    return 0;
}

// SDL's functions through the process's own SDL (tp3 has none: never called there)
static int push(SDL_Event* e) {
    static int (*f)(SDL_Event*);
    if (!f) f = (int (*)(SDL_Event*))dlsym(RTLD_DEFAULT, "SDL_PushEvent");
    return f ? f(e) : -1;
}

static void shot(SDL_Window* w, const char* path) {
    void* (*gpa)(const char*) = (void* (*)(const char*))dlsym(RTLD_DEFAULT, "SDL_GL_GetProcAddress");
    void (*size)(SDL_Window*, int*, int*) =
        (void (*)(SDL_Window*, int*, int*))dlsym(RTLD_DEFAULT, "SDL_GL_GetDrawableSize");
    if (!gpa || !size) return;
    void (*rp)(int, int, int, int, unsigned, unsigned, void*) =
        (void (*)(int, int, int, int, unsigned, unsigned, void*))gpa("glReadPixels");
    void (*rb)(unsigned) = (void (*)(unsigned))gpa("glReadBuffer");
    void (*ps)(unsigned, int) = (void (*)(unsigned, int))gpa("glPixelStorei");
    if (!rp) return;
    int W = 0, H = 0;
    size(w, &W, &H);
    unsigned char* px = malloc((size_t)W * H * 3);
    if (!px) return;
    if (rb) rb(0x0405);      // GL_BACK
    if (ps) ps(0x0D05, 1);   // GL_PACK_ALIGNMENT
    rp(0, 0, W, H, 0x1907, 0x1401, px);  // GL_RGB, GL_UNSIGNED_BYTE
    FILE* f = fopen(path, "wb");
    if (f) {
        fprintf(f, "P6\n%d %d\n255\n", W, H);
        for (int y = H - 1; y >= 0; --y) fwrite(px + (size_t)y * W * 3, 3, W, f);
        fclose(f);
    }
    free(px);
}

static void push_keys(void) {
    const char* k = getenv("SHIM_KEYS");
    if (!k) return;
    for (const char* p = k; *p; ++p) {
        if (*p == ' ' || *p == '-') continue;
        SDL_Event e;
        memset(&e, 0, sizeof e);
        e.type = SDL_KEYDOWN;
        e.key.state = SDL_PRESSED;
        e.key.keysym.sym = (SDL_Keycode)(unsigned char)*p;
        push(&e);
        e.type = SDL_KEYUP;
        e.key.state = SDL_RELEASED;
        push(&e);
    }
}

void SDL_GL_SwapWindow(SDL_Window* w) {
    static void (*real)(SDL_Window*);
    if (!real) real = dlsym(RTLD_NEXT, "SDL_GL_SwapWindow");
    const char* n = getenv("SHIM_FRAMES");
    const char* sp = getenv("SHIM_SHOT");
    if (sp && n && frames + 1 == atol(n)) shot(w, sp);
    real(w);
    double t = now_ms();
    ++frames;
    out("frame\t%.0f\t%.3f\t%.3f\n", (double)frames, t - win_ms, t - t0_ms);
    if (frames == 1) push_keys();
    if (n && atol(n) > 0 && frames == atol(n)) {
        SDL_Event e;
        memset(&e, 0, sizeof e);
        e.type = SDL_QUIT;
        push(&e);
    }
}
