/* Sanitizer builds only (cmake/sanitizers.cmake links it into every executable): dlclose that
 * leaves the library loaded.
 *
 * The Vulkan loader dlopens the driver (lavapipe, with its LLVM) and the validation layer at
 * vkCreateInstance and dlcloses them at vkDestroyInstance, so by the time LeakSanitizer looks at
 * the heap, at exit, their code is unmapped: whatever they still hold is reported with frames in
 * "<unknown module>", which no suppression can name, and among which a leak of ours would be
 * hidden. Keeping them mapped lets the report name each frame, and tests/sanitizers/lsan.supp
 * name exactly those libraries. Nothing else changes: a later dlopen of the same library finds
 * it loaded, as it would while any other handle to it is open. */
int dlclose(void* handle) {
    (void)handle;
    return 0;
}
