#include "semihosting.h"

#include <stdint.h>

enum {
    SYS_OPEN = 0x01,
    SYS_CLOSE = 0x02,
    SYS_WRITE0 = 0x04,
    SYS_WRITE = 0x05,
    SYS_READ = 0x06,
    SYS_EXIT_EXTENDED = 0x20,
    ADP_STOPPED_APPLICATION_EXIT = 0x20026,
};

static int semihosting_call(int operation, void* argument) {
    register int r0 __asm("r0") = operation;
    register void* r1 __asm("r1") = argument;
    __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static size_t string_length(const char* s) {
    size_t n = 0;
    while (s[n]) ++n;
    return n;
}

void semihosting_write0(const char* text) { semihosting_call(SYS_WRITE0, (void*)(uintptr_t)text); }

int semihosting_open(const char* path, const char* mode) {
    /* ISO C fopen modes map to semihosting mode numbers: r 0, rb 1, w 4, wb 5. */
    int m = 0;
    if (mode[0] == 'w') m = 4;
    if (mode[1] == 'b') m += 1;
    {
        uint32_t args[3];
        args[0] = (uint32_t)(uintptr_t)path;
        args[1] = (uint32_t)m;
        args[2] = (uint32_t)string_length(path);
        return semihosting_call(SYS_OPEN, args);
    }
}

size_t semihosting_read(int handle, void* buffer, size_t size) {
    uint32_t args[3];
    args[0] = (uint32_t)handle;
    args[1] = (uint32_t)(uintptr_t)buffer;
    args[2] = (uint32_t)size;
    /* The call returns the number of bytes NOT read. */
    return size - (size_t)semihosting_call(SYS_READ, args);
}

int semihosting_write(int handle, const void* buffer, size_t size) {
    uint32_t args[3];
    args[0] = (uint32_t)handle;
    args[1] = (uint32_t)(uintptr_t)buffer;
    args[2] = (uint32_t)size;
    return semihosting_call(SYS_WRITE, args);
}

void semihosting_close(int handle) {
    uint32_t args[1];
    args[0] = (uint32_t)handle;
    semihosting_call(SYS_CLOSE, args);
}

void semihosting_exit(int status) {
    /* SYS_EXIT_EXTENDED: a block (reason, status); plain SYS_EXIT on 32-bit ARM cannot carry a status. */
    uint32_t args[2];
    args[0] = ADP_STOPPED_APPLICATION_EXIT;
    args[1] = (uint32_t)status;
    semihosting_call(SYS_EXIT_EXTENDED, args);
    for (;;) {
    }
}
