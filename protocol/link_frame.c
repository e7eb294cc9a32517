#include "link_frame.h"

#include <pb_decode.h>
#include <pb_encode.h>

uint32_t magmpc_link_crc32(const uint8_t* data, size_t length) {
    uint32_t crc = 0xFFFFFFFFu;
    size_t i;
    int bit;
    for (i = 0; i < length; ++i) {
        crc ^= data[i];
        for (bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

size_t magmpc_link_cobs_encode(const uint8_t* in, size_t length, uint8_t* out, size_t capacity) {
    size_t read = 0, write = 1, code_at = 0;
    uint8_t code = 1;
    if (capacity == 0) return 0;
    while (read < length) {
        if (write >= capacity) return 0;
        if (in[read] == 0) {
            out[code_at] = code;
            code_at = write++;
            code = 1;
        } else {
            out[write++] = in[read];
            if (++code == 0xFF) {
                out[code_at] = code;
                if (write >= capacity) return 0;
                code_at = write++;
                code = 1;
            }
        }
        ++read;
    }
    out[code_at] = code;
    return write;
}

size_t magmpc_link_cobs_decode(const uint8_t* in, size_t length, uint8_t* out, size_t capacity) {
    size_t read = 0, write = 0;
    while (read < length) {
        const uint8_t code = in[read++];
        uint8_t i;
        if (code == 0) return 0;
        for (i = 1; i < code; ++i) {
            if (read >= length || in[read] == 0 || write >= capacity) return 0;
            out[write++] = in[read++];
        }
        if (code != 0xFF && read < length) {
            if (write >= capacity) return 0;
            out[write++] = 0;
        }
    }
    return write;
}

size_t magmpc_link_encode(magmpc_link_Frame* frame, uint8_t* out, size_t capacity) {
    uint8_t payload[MAGMPC_LINK_MAX_PAYLOAD];
    pb_ostream_t stream = pb_ostream_from_buffer(payload, sizeof payload - 4u);
    uint32_t crc;
    size_t n, wire;
    frame->version = MAGMPC_LINK_VERSION;
    if (!pb_encode(&stream, magmpc_link_Frame_fields, frame)) return 0;
    n = stream.bytes_written;
    crc = magmpc_link_crc32(payload, n);
    payload[n++] = (uint8_t)(crc & 0xFFu);
    payload[n++] = (uint8_t)((crc >> 8) & 0xFFu);
    payload[n++] = (uint8_t)((crc >> 16) & 0xFFu);
    payload[n++] = (uint8_t)((crc >> 24) & 0xFFu);
    if (capacity < 2u) return 0;
    out[0] = 0; /* a leading delimiter ends whatever noise came before, so this frame is not merged with it */
    wire = magmpc_link_cobs_encode(payload, n, out + 1, capacity - 2u);
    if (wire == 0) return 0;
    out[1 + wire] = 0;
    return wire + 2u;
}

void magmpc_link_rx_init(magmpc_link_rx* rx) {
    rx->length = 0;
    rx->overflowed = 0;
}

/* One complete wire frame (delimiter stripped) to a Frame. */
static magmpc_link_event magmpc_link_parse(const uint8_t* wire, size_t length, magmpc_link_Frame* out) {
    uint8_t payload[MAGMPC_LINK_MAX_PAYLOAD];
    size_t n = magmpc_link_cobs_decode(wire, length, payload, sizeof payload);
    uint32_t crc;
    pb_istream_t stream;
    if (n == 0) return MAGMPC_LINK_ERR_COBS;
    if (n <= 4u) return MAGMPC_LINK_ERR_SHORT;
    n -= 4u;
    crc = (uint32_t)payload[n] | ((uint32_t)payload[n + 1] << 8) | ((uint32_t)payload[n + 2] << 16) |
          ((uint32_t)payload[n + 3] << 24);
    if (crc != magmpc_link_crc32(payload, n)) return MAGMPC_LINK_ERR_CRC;
    stream = pb_istream_from_buffer(payload, n);
    if (!pb_decode(&stream, magmpc_link_Frame_fields, out)) return MAGMPC_LINK_ERR_DECODE;
    if (out->version != MAGMPC_LINK_VERSION) return MAGMPC_LINK_ERR_VERSION;
    if (out->which_payload == 0) return MAGMPC_LINK_ERR_TYPE;
    return MAGMPC_LINK_FRAME;
}

magmpc_link_event magmpc_link_rx_push(magmpc_link_rx* rx, uint8_t byte, magmpc_link_Frame* out) {
    magmpc_link_event event;
    if (byte != 0) {
        if (rx->overflowed) return MAGMPC_LINK_PENDING;
        if (rx->length >= sizeof rx->wire) {
            rx->overflowed = 1;
            rx->length = 0;
            return MAGMPC_LINK_ERR_OVERSIZE;
        }
        rx->wire[rx->length++] = byte;
        return MAGMPC_LINK_PENDING;
    }
    if (rx->overflowed || rx->length == 0) { /* the end of a discarded frame, or an idle delimiter */
        rx->overflowed = 0;
        rx->length = 0;
        return MAGMPC_LINK_PENDING;
    }
    event = magmpc_link_parse(rx->wire, rx->length, out);
    rx->length = 0;
    return event;
}
