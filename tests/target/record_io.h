/*
 * The cross-check programs' file protocol over semihosting: "instances.bin" holds a header of 32-bit words
 * (magic, record count, then the program's own) followed by fixed-size instance records; "results.bin" gets
 * one fixed-size result record per instance. Exit statuses: 2 cannot open, 3 bad header, 4 truncated
 * instances, 5 cannot write.
 */
#ifndef MAGMPC_TARGET_RECORD_IO_H
#define MAGMPC_TARGET_RECORD_IO_H

#include <stddef.h>
#include <stdint.h>

#include "semihosting.h"

typedef struct {
    int fin, fout;
    const char* program; /* prefix of the messages */
} record_files;

static int record_fail(const record_files* f, const char* why, int status) {
    semihosting_write0(f->program);
    semihosting_write0(why);
    return status;
}

/* Opens both files and reads the header (`words` 32-bit words) with its magic checked. Returns 0 or an exit
   status; the caller checks its own header fields. */
static int record_open(record_files* f, const char* program, uint32_t* header, size_t words, uint32_t magic) {
    f->program = program;
    f->fin = semihosting_open("instances.bin", "rb");
    f->fout = semihosting_open("results.bin", "wb");
    if (f->fin < 0 || f->fout < 0) return record_fail(f, ": cannot open instances.bin / results.bin\n", 2);
    if (semihosting_read(f->fin, header, words * sizeof *header) != words * sizeof *header || header[0] != magic)
        return record_fail(f, ": instances.bin is not a cross-check file\n", 3);
    return 0;
}

/* For each of the header's `count` records: read it into `in`, call `run`, write `out`. Closes the files.
   Returns 0 or an exit status. */
static int record_run(record_files* f, uint32_t count, void* in, size_t in_size, const void* out, size_t out_size,
                      void (*run)(void)) {
    uint32_t i;
    for (i = 0; i < count; ++i) {
        if (semihosting_read(f->fin, in, in_size) != in_size) return record_fail(f, ": truncated instances.bin\n", 4);
        run();
        if (semihosting_write(f->fout, out, out_size) != 0) return 5;
    }
    semihosting_close(f->fin);
    semihosting_close(f->fout);
    semihosting_write0(f->program);
    semihosting_write0(": done\n");
    return 0;
}

#endif
