/*
 * magmpc link framing: a Frame (magmpc_link.proto, nanopb) on the wire is
 *   COBS( protobuf(Frame) ‖ CRC-32(protobuf(Frame)) little endian ) 0x00
 * The receiver takes bytes one at a time (frames split or merged anywhere) and reports each frame or the
 * reason it was rejected. C99, no allocation; used by the firmware and by the host library.
 */
#ifndef MAGMPC_LINK_FRAME_H
#define MAGMPC_LINK_FRAME_H

#include <stddef.h>
#include <stdint.h>

#include "magmpc_link.pb.h"

#ifdef __cplusplus
extern "C" {
#endif

#define MAGMPC_LINK_VERSION 1u
#define MAGMPC_LINK_MAX_PAYLOAD (magmpc_link_Frame_size + 4u)                           /* protobuf + CRC */
#define MAGMPC_LINK_MAX_WIRE (MAGMPC_LINK_MAX_PAYLOAD + MAGMPC_LINK_MAX_PAYLOAD / 254u + 3u) /* 0x00 COBS 0x00 */

/* What the receiver made of the byte it was given. */
typedef enum magmpc_link_event {
    MAGMPC_LINK_PENDING = 0,       /* inside a frame, or between frames */
    MAGMPC_LINK_FRAME = 1,         /* *out holds a well-formed frame of this protocol version */
    MAGMPC_LINK_ERR_OVERSIZE = -1, /* more bytes than a frame can have before the delimiter */
    MAGMPC_LINK_ERR_COBS = -2,     /* not valid COBS */
    MAGMPC_LINK_ERR_SHORT = -3,    /* too short to hold a CRC */
    MAGMPC_LINK_ERR_CRC = -4,      /* CRC mismatch */
    MAGMPC_LINK_ERR_DECODE = -5,   /* not a protobuf Frame (truncated, bad field, missing required) */
    MAGMPC_LINK_ERR_VERSION = -6,  /* another protocol version */
    MAGMPC_LINK_ERR_TYPE = -7      /* no payload */
} magmpc_link_event;

#define MAGMPC_LINK_ERROR_KINDS 7 /* -1 .. -7 */

typedef struct magmpc_link_rx {
    uint8_t wire[MAGMPC_LINK_MAX_WIRE];
    size_t length;
    int overflowed; /* discard until the next delimiter */
} magmpc_link_rx;

/* CRC-32 (IEEE 802.3, reflected, as zlib). */
uint32_t magmpc_link_crc32(const uint8_t* data, size_t length);

/* COBS; both return the output length, 0 when it does not fit in `capacity` or the input is invalid. */
size_t magmpc_link_cobs_encode(const uint8_t* in, size_t length, uint8_t* out, size_t capacity);
size_t magmpc_link_cobs_decode(const uint8_t* in, size_t length, uint8_t* out, size_t capacity);

/* Encodes a frame (its version field is set here) into wire bytes, both delimiters included. Returns the
   length, 0 when it does not fit. */
size_t magmpc_link_encode(magmpc_link_Frame* frame, uint8_t* out, size_t capacity);

void magmpc_link_rx_init(magmpc_link_rx* rx);

/* Feeds one received byte. On MAGMPC_LINK_FRAME, *out is the frame; negative values say why the frame that
   just ended was rejected. */
magmpc_link_event magmpc_link_rx_push(magmpc_link_rx* rx, uint8_t byte, magmpc_link_Frame* out);

#ifdef __cplusplus
}
#endif

#endif /* MAGMPC_LINK_FRAME_H */
