/* The C codec in a few lines: the README example, built and run by `make c-test`. */
#include <stdio.h>

#include "gcu.h"

int main(void)
{
    static const uint8_t reply_bytes[] = { /* the document's Appendix 2 GCU packet */
        0x8a, 0x5e, 0x49, 0x00, 0x02, 0x12, 0x01, 0x80, 0x0c, 0xfe, 0xf4, 0x01, 0xdd, 0xfc, 0x20, 0x00, 0x4a, 0x18,
        0xff, 0xff, 0xa5, 0x03, 0x47, 0x18, 0xff, 0xff, 0x01, 0x00, 0xfe, 0xff, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
        0x00, 0x01, 0x1f, 0x32, 0x29, 0x00, 0x00, 0x06, 0x17, 0x00, 0x00, 0x24, 0xf2, 0xdf, 0x65, 0x16, 0xee, 0xaa,
        0x16, 0xa3, 0xa0, 0x00, 0x00, 0x2b, 0x01, 0x14, 0x00, 0x00, 0x00, 0x00, 0x08, 0x00, 0x00, 0x20, 0x00, 0xec,
        0x85};
    gcu_host_packet pkt;
    gcu_packet reply;
    uint8_t buf[GCU_MAX_LENGTH];
    int n;

    gcu_host_packet_init(&pkt);                 /* version 2, every field 0, null command, no sub frame */
    pkt.main.sub_request = GCU_SUB_REQUEST_SUB_FRAME_1;
    pkt.main.carrier_roll = -1132;              /* raw value: 0.01 deg, so -11.32 deg */
    pkt.command.order = GCU_ORDER_ZOOM_TO;      /* the order tags the params union */
    pkt.command.params.zoom_to.cameras = GCU_CAMERA_1;
    pkt.command.params.zoom_to.zoom = 5000;
    n = gcu_encode_host(&pkt, buf, sizeof buf); /* bytes written, or a negative gcu_status */
    if (n < 0) {
        printf("encode: %s\n", gcu_strerror(n));
        return 1;
    }
    printf("%d bytes, CRC %02x%02x\n", n, buf[n - 2], buf[n - 1]);

    n = gcu_decode(reply_bytes, sizeof reply_bytes, &reply); /* any protocol version */
    if (n != GCU_OK || reply.direction != GCU_DIRECTION_GCU || reply.u.gcu.version != GCU_VERSION) {
        printf("decode: %s\n", gcu_strerror(n));
        return 1;
    }
    printf("mode 0x%02x, %s, %ld.%ld m\n", reply.u.gcu.main.mode, gcu_model_name(reply.u.gcu.sub.pod_code),
           (long)reply.u.gcu.sub.target_distance / 10, (long)reply.u.gcu.sub.target_distance % 10);
    printf("%s %s\n", gcu_command_name(reply.u.gcu.feedback.order),
           gcu_state_name(reply.u.gcu.feedback.order, reply.u.gcu.feedback.state));
    return 0;
}
