/*
 * ARM semihosting (the calls QEMU's -semihosting answers): console output, files, exit status.
 */
#ifndef MAGMPC_SEMIHOSTING_H
#define MAGMPC_SEMIHOSTING_H

#include <stddef.h>

/* Writes a NUL-terminated string to the host console. */
void semihosting_write0(const char* text);
/* Opens a host file; mode as fopen ("rb", "wb"). Returns a handle ≥ 0, or -1. */
int semihosting_open(const char* path, const char* mode);
/* Reads up to size bytes; returns the number read. */
size_t semihosting_read(int handle, void* buffer, size_t size);
/* Writes size bytes; returns 0 on success. */
int semihosting_write(int handle, const void* buffer, size_t size);
void semihosting_close(int handle);
/* Ends the program with this exit status (0 = success). Does not return. */
void semihosting_exit(int status) __attribute__((noreturn));

#endif
