/*
 * Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
 *
 * The codec of gcu.h: the code that depends on the spec. The wire helpers, the CRC loop,
 * the framing checks and the command-table helpers are in gcu_internal.h, the stream
 * parser, GPS time and status strings in gcu_stream.c, gcu_time.c and gcu_status.c
 * (hand-written, in runtime/c/).
 * The code of each protocol version follows the shared code; an older version's frame
 * or command that is the same as the newest one's uses the newest one's code.
 */
#include "gcu_internal.h"

#include <string.h>

/* ---- CRC ---------------------------------------------------------------- */

/* CRC-16/XMODEM, the byte table of poly 0x1021 (MSB first), and with GCU_CRC_SLICE8 the
 * seven more of slice-by-8 (4096 bytes of tables against 512; the same results): the loop
 * over them is crc16_msb_first() in gcu_internal.h. */
#ifdef GCU_CRC_SLICE8
#define CRC_TABLE_COUNT 8
#else
#define CRC_TABLE_COUNT 1
#endif
static const uint16_t CRC_TABLES[CRC_TABLE_COUNT][256] = {
    {
        0x0000u, 0x1021u, 0x2042u, 0x3063u, 0x4084u, 0x50A5u, 0x60C6u, 0x70E7u,
        0x8108u, 0x9129u, 0xA14Au, 0xB16Bu, 0xC18Cu, 0xD1ADu, 0xE1CEu, 0xF1EFu,
        0x1231u, 0x0210u, 0x3273u, 0x2252u, 0x52B5u, 0x4294u, 0x72F7u, 0x62D6u,
        0x9339u, 0x8318u, 0xB37Bu, 0xA35Au, 0xD3BDu, 0xC39Cu, 0xF3FFu, 0xE3DEu,
        0x2462u, 0x3443u, 0x0420u, 0x1401u, 0x64E6u, 0x74C7u, 0x44A4u, 0x5485u,
        0xA56Au, 0xB54Bu, 0x8528u, 0x9509u, 0xE5EEu, 0xF5CFu, 0xC5ACu, 0xD58Du,
        0x3653u, 0x2672u, 0x1611u, 0x0630u, 0x76D7u, 0x66F6u, 0x5695u, 0x46B4u,
        0xB75Bu, 0xA77Au, 0x9719u, 0x8738u, 0xF7DFu, 0xE7FEu, 0xD79Du, 0xC7BCu,
        0x48C4u, 0x58E5u, 0x6886u, 0x78A7u, 0x0840u, 0x1861u, 0x2802u, 0x3823u,
        0xC9CCu, 0xD9EDu, 0xE98Eu, 0xF9AFu, 0x8948u, 0x9969u, 0xA90Au, 0xB92Bu,
        0x5AF5u, 0x4AD4u, 0x7AB7u, 0x6A96u, 0x1A71u, 0x0A50u, 0x3A33u, 0x2A12u,
        0xDBFDu, 0xCBDCu, 0xFBBFu, 0xEB9Eu, 0x9B79u, 0x8B58u, 0xBB3Bu, 0xAB1Au,
        0x6CA6u, 0x7C87u, 0x4CE4u, 0x5CC5u, 0x2C22u, 0x3C03u, 0x0C60u, 0x1C41u,
        0xEDAEu, 0xFD8Fu, 0xCDECu, 0xDDCDu, 0xAD2Au, 0xBD0Bu, 0x8D68u, 0x9D49u,
        0x7E97u, 0x6EB6u, 0x5ED5u, 0x4EF4u, 0x3E13u, 0x2E32u, 0x1E51u, 0x0E70u,
        0xFF9Fu, 0xEFBEu, 0xDFDDu, 0xCFFCu, 0xBF1Bu, 0xAF3Au, 0x9F59u, 0x8F78u,
        0x9188u, 0x81A9u, 0xB1CAu, 0xA1EBu, 0xD10Cu, 0xC12Du, 0xF14Eu, 0xE16Fu,
        0x1080u, 0x00A1u, 0x30C2u, 0x20E3u, 0x5004u, 0x4025u, 0x7046u, 0x6067u,
        0x83B9u, 0x9398u, 0xA3FBu, 0xB3DAu, 0xC33Du, 0xD31Cu, 0xE37Fu, 0xF35Eu,
        0x02B1u, 0x1290u, 0x22F3u, 0x32D2u, 0x4235u, 0x5214u, 0x6277u, 0x7256u,
        0xB5EAu, 0xA5CBu, 0x95A8u, 0x8589u, 0xF56Eu, 0xE54Fu, 0xD52Cu, 0xC50Du,
        0x34E2u, 0x24C3u, 0x14A0u, 0x0481u, 0x7466u, 0x6447u, 0x5424u, 0x4405u,
        0xA7DBu, 0xB7FAu, 0x8799u, 0x97B8u, 0xE75Fu, 0xF77Eu, 0xC71Du, 0xD73Cu,
        0x26D3u, 0x36F2u, 0x0691u, 0x16B0u, 0x6657u, 0x7676u, 0x4615u, 0x5634u,
        0xD94Cu, 0xC96Du, 0xF90Eu, 0xE92Fu, 0x99C8u, 0x89E9u, 0xB98Au, 0xA9ABu,
        0x5844u, 0x4865u, 0x7806u, 0x6827u, 0x18C0u, 0x08E1u, 0x3882u, 0x28A3u,
        0xCB7Du, 0xDB5Cu, 0xEB3Fu, 0xFB1Eu, 0x8BF9u, 0x9BD8u, 0xABBBu, 0xBB9Au,
        0x4A75u, 0x5A54u, 0x6A37u, 0x7A16u, 0x0AF1u, 0x1AD0u, 0x2AB3u, 0x3A92u,
        0xFD2Eu, 0xED0Fu, 0xDD6Cu, 0xCD4Du, 0xBDAAu, 0xAD8Bu, 0x9DE8u, 0x8DC9u,
        0x7C26u, 0x6C07u, 0x5C64u, 0x4C45u, 0x3CA2u, 0x2C83u, 0x1CE0u, 0x0CC1u,
        0xEF1Fu, 0xFF3Eu, 0xCF5Du, 0xDF7Cu, 0xAF9Bu, 0xBFBAu, 0x8FD9u, 0x9FF8u,
        0x6E17u, 0x7E36u, 0x4E55u, 0x5E74u, 0x2E93u, 0x3EB2u, 0x0ED1u, 0x1EF0u
    },
#ifdef GCU_CRC_SLICE8
    {
        0x0000u, 0x3331u, 0x6662u, 0x5553u, 0xCCC4u, 0xFFF5u, 0xAAA6u, 0x9997u,
        0x89A9u, 0xBA98u, 0xEFCBu, 0xDCFAu, 0x456Du, 0x765Cu, 0x230Fu, 0x103Eu,
        0x0373u, 0x3042u, 0x6511u, 0x5620u, 0xCFB7u, 0xFC86u, 0xA9D5u, 0x9AE4u,
        0x8ADAu, 0xB9EBu, 0xECB8u, 0xDF89u, 0x461Eu, 0x752Fu, 0x207Cu, 0x134Du,
        0x06E6u, 0x35D7u, 0x6084u, 0x53B5u, 0xCA22u, 0xF913u, 0xAC40u, 0x9F71u,
        0x8F4Fu, 0xBC7Eu, 0xE92Du, 0xDA1Cu, 0x438Bu, 0x70BAu, 0x25E9u, 0x16D8u,
        0x0595u, 0x36A4u, 0x63F7u, 0x50C6u, 0xC951u, 0xFA60u, 0xAF33u, 0x9C02u,
        0x8C3Cu, 0xBF0Du, 0xEA5Eu, 0xD96Fu, 0x40F8u, 0x73C9u, 0x269Au, 0x15ABu,
        0x0DCCu, 0x3EFDu, 0x6BAEu, 0x589Fu, 0xC108u, 0xF239u, 0xA76Au, 0x945Bu,
        0x8465u, 0xB754u, 0xE207u, 0xD136u, 0x48A1u, 0x7B90u, 0x2EC3u, 0x1DF2u,
        0x0EBFu, 0x3D8Eu, 0x68DDu, 0x5BECu, 0xC27Bu, 0xF14Au, 0xA419u, 0x9728u,
        0x8716u, 0xB427u, 0xE174u, 0xD245u, 0x4BD2u, 0x78E3u, 0x2DB0u, 0x1E81u,
        0x0B2Au, 0x381Bu, 0x6D48u, 0x5E79u, 0xC7EEu, 0xF4DFu, 0xA18Cu, 0x92BDu,
        0x8283u, 0xB1B2u, 0xE4E1u, 0xD7D0u, 0x4E47u, 0x7D76u, 0x2825u, 0x1B14u,
        0x0859u, 0x3B68u, 0x6E3Bu, 0x5D0Au, 0xC49Du, 0xF7ACu, 0xA2FFu, 0x91CEu,
        0x81F0u, 0xB2C1u, 0xE792u, 0xD4A3u, 0x4D34u, 0x7E05u, 0x2B56u, 0x1867u,
        0x1B98u, 0x28A9u, 0x7DFAu, 0x4ECBu, 0xD75Cu, 0xE46Du, 0xB13Eu, 0x820Fu,
        0x9231u, 0xA100u, 0xF453u, 0xC762u, 0x5EF5u, 0x6DC4u, 0x3897u, 0x0BA6u,
        0x18EBu, 0x2BDAu, 0x7E89u, 0x4DB8u, 0xD42Fu, 0xE71Eu, 0xB24Du, 0x817Cu,
        0x9142u, 0xA273u, 0xF720u, 0xC411u, 0x5D86u, 0x6EB7u, 0x3BE4u, 0x08D5u,
        0x1D7Eu, 0x2E4Fu, 0x7B1Cu, 0x482Du, 0xD1BAu, 0xE28Bu, 0xB7D8u, 0x84E9u,
        0x94D7u, 0xA7E6u, 0xF2B5u, 0xC184u, 0x5813u, 0x6B22u, 0x3E71u, 0x0D40u,
        0x1E0Du, 0x2D3Cu, 0x786Fu, 0x4B5Eu, 0xD2C9u, 0xE1F8u, 0xB4ABu, 0x879Au,
        0x97A4u, 0xA495u, 0xF1C6u, 0xC2F7u, 0x5B60u, 0x6851u, 0x3D02u, 0x0E33u,
        0x1654u, 0x2565u, 0x7036u, 0x4307u, 0xDA90u, 0xE9A1u, 0xBCF2u, 0x8FC3u,
        0x9FFDu, 0xACCCu, 0xF99Fu, 0xCAAEu, 0x5339u, 0x6008u, 0x355Bu, 0x066Au,
        0x1527u, 0x2616u, 0x7345u, 0x4074u, 0xD9E3u, 0xEAD2u, 0xBF81u, 0x8CB0u,
        0x9C8Eu, 0xAFBFu, 0xFAECu, 0xC9DDu, 0x504Au, 0x637Bu, 0x3628u, 0x0519u,
        0x10B2u, 0x2383u, 0x76D0u, 0x45E1u, 0xDC76u, 0xEF47u, 0xBA14u, 0x8925u,
        0x991Bu, 0xAA2Au, 0xFF79u, 0xCC48u, 0x55DFu, 0x66EEu, 0x33BDu, 0x008Cu,
        0x13C1u, 0x20F0u, 0x75A3u, 0x4692u, 0xDF05u, 0xEC34u, 0xB967u, 0x8A56u,
        0x9A68u, 0xA959u, 0xFC0Au, 0xCF3Bu, 0x56ACu, 0x659Du, 0x30CEu, 0x03FFu
    },
    {
        0x0000u, 0x3730u, 0x6E60u, 0x5950u, 0xDCC0u, 0xEBF0u, 0xB2A0u, 0x8590u,
        0xA9A1u, 0x9E91u, 0xC7C1u, 0xF0F1u, 0x7561u, 0x4251u, 0x1B01u, 0x2C31u,
        0x4363u, 0x7453u, 0x2D03u, 0x1A33u, 0x9FA3u, 0xA893u, 0xF1C3u, 0xC6F3u,
        0xEAC2u, 0xDDF2u, 0x84A2u, 0xB392u, 0x3602u, 0x0132u, 0x5862u, 0x6F52u,
        0x86C6u, 0xB1F6u, 0xE8A6u, 0xDF96u, 0x5A06u, 0x6D36u, 0x3466u, 0x0356u,
        0x2F67u, 0x1857u, 0x4107u, 0x7637u, 0xF3A7u, 0xC497u, 0x9DC7u, 0xAAF7u,
        0xC5A5u, 0xF295u, 0xABC5u, 0x9CF5u, 0x1965u, 0x2E55u, 0x7705u, 0x4035u,
        0x6C04u, 0x5B34u, 0x0264u, 0x3554u, 0xB0C4u, 0x87F4u, 0xDEA4u, 0xE994u,
        0x1DADu, 0x2A9Du, 0x73CDu, 0x44FDu, 0xC16Du, 0xF65Du, 0xAF0Du, 0x983Du,
        0xB40Cu, 0x833Cu, 0xDA6Cu, 0xED5Cu, 0x68CCu, 0x5FFCu, 0x06ACu, 0x319Cu,
        0x5ECEu, 0x69FEu, 0x30AEu, 0x079Eu, 0x820Eu, 0xB53Eu, 0xEC6Eu, 0xDB5Eu,
        0xF76Fu, 0xC05Fu, 0x990Fu, 0xAE3Fu, 0x2BAFu, 0x1C9Fu, 0x45CFu, 0x72FFu,
        0x9B6Bu, 0xAC5Bu, 0xF50Bu, 0xC23Bu, 0x47ABu, 0x709Bu, 0x29CBu, 0x1EFBu,
        0x32CAu, 0x05FAu, 0x5CAAu, 0x6B9Au, 0xEE0Au, 0xD93Au, 0x806Au, 0xB75Au,
        0xD808u, 0xEF38u, 0xB668u, 0x8158u, 0x04C8u, 0x33F8u, 0x6AA8u, 0x5D98u,
        0x71A9u, 0x4699u, 0x1FC9u, 0x28F9u, 0xAD69u, 0x9A59u, 0xC309u, 0xF439u,
        0x3B5Au, 0x0C6Au, 0x553Au, 0x620Au, 0xE79Au, 0xD0AAu, 0x89FAu, 0xBECAu,
        0x92FBu, 0xA5CBu, 0xFC9Bu, 0xCBABu, 0x4E3Bu, 0x790Bu, 0x205Bu, 0x176Bu,
        0x7839u, 0x4F09u, 0x1659u, 0x2169u, 0xA4F9u, 0x93C9u, 0xCA99u, 0xFDA9u,
        0xD198u, 0xE6A8u, 0xBFF8u, 0x88C8u, 0x0D58u, 0x3A68u, 0x6338u, 0x5408u,
        0xBD9Cu, 0x8AACu, 0xD3FCu, 0xE4CCu, 0x615Cu, 0x566Cu, 0x0F3Cu, 0x380Cu,
        0x143Du, 0x230Du, 0x7A5Du, 0x4D6Du, 0xC8FDu, 0xFFCDu, 0xA69Du, 0x91ADu,
        0xFEFFu, 0xC9CFu, 0x909Fu, 0xA7AFu, 0x223Fu, 0x150Fu, 0x4C5Fu, 0x7B6Fu,
        0x575Eu, 0x606Eu, 0x393Eu, 0x0E0Eu, 0x8B9Eu, 0xBCAEu, 0xE5FEu, 0xD2CEu,
        0x26F7u, 0x11C7u, 0x4897u, 0x7FA7u, 0xFA37u, 0xCD07u, 0x9457u, 0xA367u,
        0x8F56u, 0xB866u, 0xE136u, 0xD606u, 0x5396u, 0x64A6u, 0x3DF6u, 0x0AC6u,
        0x6594u, 0x52A4u, 0x0BF4u, 0x3CC4u, 0xB954u, 0x8E64u, 0xD734u, 0xE004u,
        0xCC35u, 0xFB05u, 0xA255u, 0x9565u, 0x10F5u, 0x27C5u, 0x7E95u, 0x49A5u,
        0xA031u, 0x9701u, 0xCE51u, 0xF961u, 0x7CF1u, 0x4BC1u, 0x1291u, 0x25A1u,
        0x0990u, 0x3EA0u, 0x67F0u, 0x50C0u, 0xD550u, 0xE260u, 0xBB30u, 0x8C00u,
        0xE352u, 0xD462u, 0x8D32u, 0xBA02u, 0x3F92u, 0x08A2u, 0x51F2u, 0x66C2u,
        0x4AF3u, 0x7DC3u, 0x2493u, 0x13A3u, 0x9633u, 0xA103u, 0xF853u, 0xCF63u
    },
    {
        0x0000u, 0x76B4u, 0xED68u, 0x9BDCu, 0xCAF1u, 0xBC45u, 0x2799u, 0x512Du,
        0x85C3u, 0xF377u, 0x68ABu, 0x1E1Fu, 0x4F32u, 0x3986u, 0xA25Au, 0xD4EEu,
        0x1BA7u, 0x6D13u, 0xF6CFu, 0x807Bu, 0xD156u, 0xA7E2u, 0x3C3Eu, 0x4A8Au,
        0x9E64u, 0xE8D0u, 0x730Cu, 0x05B8u, 0x5495u, 0x2221u, 0xB9FDu, 0xCF49u,
        0x374Eu, 0x41FAu, 0xDA26u, 0xAC92u, 0xFDBFu, 0x8B0Bu, 0x10D7u, 0x6663u,
        0xB28Du, 0xC439u, 0x5FE5u, 0x2951u, 0x787Cu, 0x0EC8u, 0x9514u, 0xE3A0u,
        0x2CE9u, 0x5A5Du, 0xC181u, 0xB735u, 0xE618u, 0x90ACu, 0x0B70u, 0x7DC4u,
        0xA92Au, 0xDF9Eu, 0x4442u, 0x32F6u, 0x63DBu, 0x156Fu, 0x8EB3u, 0xF807u,
        0x6E9Cu, 0x1828u, 0x83F4u, 0xF540u, 0xA46Du, 0xD2D9u, 0x4905u, 0x3FB1u,
        0xEB5Fu, 0x9DEBu, 0x0637u, 0x7083u, 0x21AEu, 0x571Au, 0xCCC6u, 0xBA72u,
        0x753Bu, 0x038Fu, 0x9853u, 0xEEE7u, 0xBFCAu, 0xC97Eu, 0x52A2u, 0x2416u,
        0xF0F8u, 0x864Cu, 0x1D90u, 0x6B24u, 0x3A09u, 0x4CBDu, 0xD761u, 0xA1D5u,
        0x59D2u, 0x2F66u, 0xB4BAu, 0xC20Eu, 0x9323u, 0xE597u, 0x7E4Bu, 0x08FFu,
        0xDC11u, 0xAAA5u, 0x3179u, 0x47CDu, 0x16E0u, 0x6054u, 0xFB88u, 0x8D3Cu,
        0x4275u, 0x34C1u, 0xAF1Du, 0xD9A9u, 0x8884u, 0xFE30u, 0x65ECu, 0x1358u,
        0xC7B6u, 0xB102u, 0x2ADEu, 0x5C6Au, 0x0D47u, 0x7BF3u, 0xE02Fu, 0x969Bu,
        0xDD38u, 0xAB8Cu, 0x3050u, 0x46E4u, 0x17C9u, 0x617Du, 0xFAA1u, 0x8C15u,
        0x58FBu, 0x2E4Fu, 0xB593u, 0xC327u, 0x920Au, 0xE4BEu, 0x7F62u, 0x09D6u,
        0xC69Fu, 0xB02Bu, 0x2BF7u, 0x5D43u, 0x0C6Eu, 0x7ADAu, 0xE106u, 0x97B2u,
        0x435Cu, 0x35E8u, 0xAE34u, 0xD880u, 0x89ADu, 0xFF19u, 0x64C5u, 0x1271u,
        0xEA76u, 0x9CC2u, 0x071Eu, 0x71AAu, 0x2087u, 0x5633u, 0xCDEFu, 0xBB5Bu,
        0x6FB5u, 0x1901u, 0x82DDu, 0xF469u, 0xA544u, 0xD3F0u, 0x482Cu, 0x3E98u,
        0xF1D1u, 0x8765u, 0x1CB9u, 0x6A0Du, 0x3B20u, 0x4D94u, 0xD648u, 0xA0FCu,
        0x7412u, 0x02A6u, 0x997Au, 0xEFCEu, 0xBEE3u, 0xC857u, 0x538Bu, 0x253Fu,
        0xB3A4u, 0xC510u, 0x5ECCu, 0x2878u, 0x7955u, 0x0FE1u, 0x943Du, 0xE289u,
        0x3667u, 0x40D3u, 0xDB0Fu, 0xADBBu, 0xFC96u, 0x8A22u, 0x11FEu, 0x674Au,
        0xA803u, 0xDEB7u, 0x456Bu, 0x33DFu, 0x62F2u, 0x1446u, 0x8F9Au, 0xF92Eu,
        0x2DC0u, 0x5B74u, 0xC0A8u, 0xB61Cu, 0xE731u, 0x9185u, 0x0A59u, 0x7CEDu,
        0x84EAu, 0xF25Eu, 0x6982u, 0x1F36u, 0x4E1Bu, 0x38AFu, 0xA373u, 0xD5C7u,
        0x0129u, 0x779Du, 0xEC41u, 0x9AF5u, 0xCBD8u, 0xBD6Cu, 0x26B0u, 0x5004u,
        0x9F4Du, 0xE9F9u, 0x7225u, 0x0491u, 0x55BCu, 0x2308u, 0xB8D4u, 0xCE60u,
        0x1A8Eu, 0x6C3Au, 0xF7E6u, 0x8152u, 0xD07Fu, 0xA6CBu, 0x3D17u, 0x4BA3u
    },
    {
        0x0000u, 0xAA51u, 0x4483u, 0xEED2u, 0x8906u, 0x2357u, 0xCD85u, 0x67D4u,
        0x022Du, 0xA87Cu, 0x46AEu, 0xECFFu, 0x8B2Bu, 0x217Au, 0xCFA8u, 0x65F9u,
        0x045Au, 0xAE0Bu, 0x40D9u, 0xEA88u, 0x8D5Cu, 0x270Du, 0xC9DFu, 0x638Eu,
        0x0677u, 0xAC26u, 0x42F4u, 0xE8A5u, 0x8F71u, 0x2520u, 0xCBF2u, 0x61A3u,
        0x08B4u, 0xA2E5u, 0x4C37u, 0xE666u, 0x81B2u, 0x2BE3u, 0xC531u, 0x6F60u,
        0x0A99u, 0xA0C8u, 0x4E1Au, 0xE44Bu, 0x839Fu, 0x29CEu, 0xC71Cu, 0x6D4Du,
        0x0CEEu, 0xA6BFu, 0x486Du, 0xE23Cu, 0x85E8u, 0x2FB9u, 0xC16Bu, 0x6B3Au,
        0x0EC3u, 0xA492u, 0x4A40u, 0xE011u, 0x87C5u, 0x2D94u, 0xC346u, 0x6917u,
        0x1168u, 0xBB39u, 0x55EBu, 0xFFBAu, 0x986Eu, 0x323Fu, 0xDCEDu, 0x76BCu,
        0x1345u, 0xB914u, 0x57C6u, 0xFD97u, 0x9A43u, 0x3012u, 0xDEC0u, 0x7491u,
        0x1532u, 0xBF63u, 0x51B1u, 0xFBE0u, 0x9C34u, 0x3665u, 0xD8B7u, 0x72E6u,
        0x171Fu, 0xBD4Eu, 0x539Cu, 0xF9CDu, 0x9E19u, 0x3448u, 0xDA9Au, 0x70CBu,
        0x19DCu, 0xB38Du, 0x5D5Fu, 0xF70Eu, 0x90DAu, 0x3A8Bu, 0xD459u, 0x7E08u,
        0x1BF1u, 0xB1A0u, 0x5F72u, 0xF523u, 0x92F7u, 0x38A6u, 0xD674u, 0x7C25u,
        0x1D86u, 0xB7D7u, 0x5905u, 0xF354u, 0x9480u, 0x3ED1u, 0xD003u, 0x7A52u,
        0x1FABu, 0xB5FAu, 0x5B28u, 0xF179u, 0x96ADu, 0x3CFCu, 0xD22Eu, 0x787Fu,
        0x22D0u, 0x8881u, 0x6653u, 0xCC02u, 0xABD6u, 0x0187u, 0xEF55u, 0x4504u,
        0x20FDu, 0x8AACu, 0x647Eu, 0xCE2Fu, 0xA9FBu, 0x03AAu, 0xED78u, 0x4729u,
        0x268Au, 0x8CDBu, 0x6209u, 0xC858u, 0xAF8Cu, 0x05DDu, 0xEB0Fu, 0x415Eu,
        0x24A7u, 0x8EF6u, 0x6024u, 0xCA75u, 0xADA1u, 0x07F0u, 0xE922u, 0x4373u,
        0x2A64u, 0x8035u, 0x6EE7u, 0xC4B6u, 0xA362u, 0x0933u, 0xE7E1u, 0x4DB0u,
        0x2849u, 0x8218u, 0x6CCAu, 0xC69Bu, 0xA14Fu, 0x0B1Eu, 0xE5CCu, 0x4F9Du,
        0x2E3Eu, 0x846Fu, 0x6ABDu, 0xC0ECu, 0xA738u, 0x0D69u, 0xE3BBu, 0x49EAu,
        0x2C13u, 0x8642u, 0x6890u, 0xC2C1u, 0xA515u, 0x0F44u, 0xE196u, 0x4BC7u,
        0x33B8u, 0x99E9u, 0x773Bu, 0xDD6Au, 0xBABEu, 0x10EFu, 0xFE3Du, 0x546Cu,
        0x3195u, 0x9BC4u, 0x7516u, 0xDF47u, 0xB893u, 0x12C2u, 0xFC10u, 0x5641u,
        0x37E2u, 0x9DB3u, 0x7361u, 0xD930u, 0xBEE4u, 0x14B5u, 0xFA67u, 0x5036u,
        0x35CFu, 0x9F9Eu, 0x714Cu, 0xDB1Du, 0xBCC9u, 0x1698u, 0xF84Au, 0x521Bu,
        0x3B0Cu, 0x915Du, 0x7F8Fu, 0xD5DEu, 0xB20Au, 0x185Bu, 0xF689u, 0x5CD8u,
        0x3921u, 0x9370u, 0x7DA2u, 0xD7F3u, 0xB027u, 0x1A76u, 0xF4A4u, 0x5EF5u,
        0x3F56u, 0x9507u, 0x7BD5u, 0xD184u, 0xB650u, 0x1C01u, 0xF2D3u, 0x5882u,
        0x3D7Bu, 0x972Au, 0x79F8u, 0xD3A9u, 0xB47Du, 0x1E2Cu, 0xF0FEu, 0x5AAFu
    },
    {
        0x0000u, 0x45A0u, 0x8B40u, 0xCEE0u, 0x06A1u, 0x4301u, 0x8DE1u, 0xC841u,
        0x0D42u, 0x48E2u, 0x8602u, 0xC3A2u, 0x0BE3u, 0x4E43u, 0x80A3u, 0xC503u,
        0x1A84u, 0x5F24u, 0x91C4u, 0xD464u, 0x1C25u, 0x5985u, 0x9765u, 0xD2C5u,
        0x17C6u, 0x5266u, 0x9C86u, 0xD926u, 0x1167u, 0x54C7u, 0x9A27u, 0xDF87u,
        0x3508u, 0x70A8u, 0xBE48u, 0xFBE8u, 0x33A9u, 0x7609u, 0xB8E9u, 0xFD49u,
        0x384Au, 0x7DEAu, 0xB30Au, 0xF6AAu, 0x3EEBu, 0x7B4Bu, 0xB5ABu, 0xF00Bu,
        0x2F8Cu, 0x6A2Cu, 0xA4CCu, 0xE16Cu, 0x292Du, 0x6C8Du, 0xA26Du, 0xE7CDu,
        0x22CEu, 0x676Eu, 0xA98Eu, 0xEC2Eu, 0x246Fu, 0x61CFu, 0xAF2Fu, 0xEA8Fu,
        0x6A10u, 0x2FB0u, 0xE150u, 0xA4F0u, 0x6CB1u, 0x2911u, 0xE7F1u, 0xA251u,
        0x6752u, 0x22F2u, 0xEC12u, 0xA9B2u, 0x61F3u, 0x2453u, 0xEAB3u, 0xAF13u,
        0x7094u, 0x3534u, 0xFBD4u, 0xBE74u, 0x7635u, 0x3395u, 0xFD75u, 0xB8D5u,
        0x7DD6u, 0x3876u, 0xF696u, 0xB336u, 0x7B77u, 0x3ED7u, 0xF037u, 0xB597u,
        0x5F18u, 0x1AB8u, 0xD458u, 0x91F8u, 0x59B9u, 0x1C19u, 0xD2F9u, 0x9759u,
        0x525Au, 0x17FAu, 0xD91Au, 0x9CBAu, 0x54FBu, 0x115Bu, 0xDFBBu, 0x9A1Bu,
        0x459Cu, 0x003Cu, 0xCEDCu, 0x8B7Cu, 0x433Du, 0x069Du, 0xC87Du, 0x8DDDu,
        0x48DEu, 0x0D7Eu, 0xC39Eu, 0x863Eu, 0x4E7Fu, 0x0BDFu, 0xC53Fu, 0x809Fu,
        0xD420u, 0x9180u, 0x5F60u, 0x1AC0u, 0xD281u, 0x9721u, 0x59C1u, 0x1C61u,
        0xD962u, 0x9CC2u, 0x5222u, 0x1782u, 0xDFC3u, 0x9A63u, 0x5483u, 0x1123u,
        0xCEA4u, 0x8B04u, 0x45E4u, 0x0044u, 0xC805u, 0x8DA5u, 0x4345u, 0x06E5u,
        0xC3E6u, 0x8646u, 0x48A6u, 0x0D06u, 0xC547u, 0x80E7u, 0x4E07u, 0x0BA7u,
        0xE128u, 0xA488u, 0x6A68u, 0x2FC8u, 0xE789u, 0xA229u, 0x6CC9u, 0x2969u,
        0xEC6Au, 0xA9CAu, 0x672Au, 0x228Au, 0xEACBu, 0xAF6Bu, 0x618Bu, 0x242Bu,
        0xFBACu, 0xBE0Cu, 0x70ECu, 0x354Cu, 0xFD0Du, 0xB8ADu, 0x764Du, 0x33EDu,
        0xF6EEu, 0xB34Eu, 0x7DAEu, 0x380Eu, 0xF04Fu, 0xB5EFu, 0x7B0Fu, 0x3EAFu,
        0xBE30u, 0xFB90u, 0x3570u, 0x70D0u, 0xB891u, 0xFD31u, 0x33D1u, 0x7671u,
        0xB372u, 0xF6D2u, 0x3832u, 0x7D92u, 0xB5D3u, 0xF073u, 0x3E93u, 0x7B33u,
        0xA4B4u, 0xE114u, 0x2FF4u, 0x6A54u, 0xA215u, 0xE7B5u, 0x2955u, 0x6CF5u,
        0xA9F6u, 0xEC56u, 0x22B6u, 0x6716u, 0xAF57u, 0xEAF7u, 0x2417u, 0x61B7u,
        0x8B38u, 0xCE98u, 0x0078u, 0x45D8u, 0x8D99u, 0xC839u, 0x06D9u, 0x4379u,
        0x867Au, 0xC3DAu, 0x0D3Au, 0x489Au, 0x80DBu, 0xC57Bu, 0x0B9Bu, 0x4E3Bu,
        0x91BCu, 0xD41Cu, 0x1AFCu, 0x5F5Cu, 0x971Du, 0xD2BDu, 0x1C5Du, 0x59FDu,
        0x9CFEu, 0xD95Eu, 0x17BEu, 0x521Eu, 0x9A5Fu, 0xDFFFu, 0x111Fu, 0x54BFu
    },
    {
        0x0000u, 0xB861u, 0x60E3u, 0xD882u, 0xC1C6u, 0x79A7u, 0xA125u, 0x1944u,
        0x93ADu, 0x2BCCu, 0xF34Eu, 0x4B2Fu, 0x526Bu, 0xEA0Au, 0x3288u, 0x8AE9u,
        0x377Bu, 0x8F1Au, 0x5798u, 0xEFF9u, 0xF6BDu, 0x4EDCu, 0x965Eu, 0x2E3Fu,
        0xA4D6u, 0x1CB7u, 0xC435u, 0x7C54u, 0x6510u, 0xDD71u, 0x05F3u, 0xBD92u,
        0x6EF6u, 0xD697u, 0x0E15u, 0xB674u, 0xAF30u, 0x1751u, 0xCFD3u, 0x77B2u,
        0xFD5Bu, 0x453Au, 0x9DB8u, 0x25D9u, 0x3C9Du, 0x84FCu, 0x5C7Eu, 0xE41Fu,
        0x598Du, 0xE1ECu, 0x396Eu, 0x810Fu, 0x984Bu, 0x202Au, 0xF8A8u, 0x40C9u,
        0xCA20u, 0x7241u, 0xAAC3u, 0x12A2u, 0x0BE6u, 0xB387u, 0x6B05u, 0xD364u,
        0xDDECu, 0x658Du, 0xBD0Fu, 0x056Eu, 0x1C2Au, 0xA44Bu, 0x7CC9u, 0xC4A8u,
        0x4E41u, 0xF620u, 0x2EA2u, 0x96C3u, 0x8F87u, 0x37E6u, 0xEF64u, 0x5705u,
        0xEA97u, 0x52F6u, 0x8A74u, 0x3215u, 0x2B51u, 0x9330u, 0x4BB2u, 0xF3D3u,
        0x793Au, 0xC15Bu, 0x19D9u, 0xA1B8u, 0xB8FCu, 0x009Du, 0xD81Fu, 0x607Eu,
        0xB31Au, 0x0B7Bu, 0xD3F9u, 0x6B98u, 0x72DCu, 0xCABDu, 0x123Fu, 0xAA5Eu,
        0x20B7u, 0x98D6u, 0x4054u, 0xF835u, 0xE171u, 0x5910u, 0x8192u, 0x39F3u,
        0x8461u, 0x3C00u, 0xE482u, 0x5CE3u, 0x45A7u, 0xFDC6u, 0x2544u, 0x9D25u,
        0x17CCu, 0xAFADu, 0x772Fu, 0xCF4Eu, 0xD60Au, 0x6E6Bu, 0xB6E9u, 0x0E88u,
        0xABF9u, 0x1398u, 0xCB1Au, 0x737Bu, 0x6A3Fu, 0xD25Eu, 0x0ADCu, 0xB2BDu,
        0x3854u, 0x8035u, 0x58B7u, 0xE0D6u, 0xF992u, 0x41F3u, 0x9971u, 0x2110u,
        0x9C82u, 0x24E3u, 0xFC61u, 0x4400u, 0x5D44u, 0xE525u, 0x3DA7u, 0x85C6u,
        0x0F2Fu, 0xB74Eu, 0x6FCCu, 0xD7ADu, 0xCEE9u, 0x7688u, 0xAE0Au, 0x166Bu,
        0xC50Fu, 0x7D6Eu, 0xA5ECu, 0x1D8Du, 0x04C9u, 0xBCA8u, 0x642Au, 0xDC4Bu,
        0x56A2u, 0xEEC3u, 0x3641u, 0x8E20u, 0x9764u, 0x2F05u, 0xF787u, 0x4FE6u,
        0xF274u, 0x4A15u, 0x9297u, 0x2AF6u, 0x33B2u, 0x8BD3u, 0x5351u, 0xEB30u,
        0x61D9u, 0xD9B8u, 0x013Au, 0xB95Bu, 0xA01Fu, 0x187Eu, 0xC0FCu, 0x789Du,
        0x7615u, 0xCE74u, 0x16F6u, 0xAE97u, 0xB7D3u, 0x0FB2u, 0xD730u, 0x6F51u,
        0xE5B8u, 0x5DD9u, 0x855Bu, 0x3D3Au, 0x247Eu, 0x9C1Fu, 0x449Du, 0xFCFCu,
        0x416Eu, 0xF90Fu, 0x218Du, 0x99ECu, 0x80A8u, 0x38C9u, 0xE04Bu, 0x582Au,
        0xD2C3u, 0x6AA2u, 0xB220u, 0x0A41u, 0x1305u, 0xAB64u, 0x73E6u, 0xCB87u,
        0x18E3u, 0xA082u, 0x7800u, 0xC061u, 0xD925u, 0x6144u, 0xB9C6u, 0x01A7u,
        0x8B4Eu, 0x332Fu, 0xEBADu, 0x53CCu, 0x4A88u, 0xF2E9u, 0x2A6Bu, 0x920Au,
        0x2F98u, 0x97F9u, 0x4F7Bu, 0xF71Au, 0xEE5Eu, 0x563Fu, 0x8EBDu, 0x36DCu,
        0xBC35u, 0x0454u, 0xDCD6u, 0x64B7u, 0x7DF3u, 0xC592u, 0x1D10u, 0xA571u
    },
    {
        0x0000u, 0x47D3u, 0x8FA6u, 0xC875u, 0x0F6Du, 0x48BEu, 0x80CBu, 0xC718u,
        0x1EDAu, 0x5909u, 0x917Cu, 0xD6AFu, 0x11B7u, 0x5664u, 0x9E11u, 0xD9C2u,
        0x3DB4u, 0x7A67u, 0xB212u, 0xF5C1u, 0x32D9u, 0x750Au, 0xBD7Fu, 0xFAACu,
        0x236Eu, 0x64BDu, 0xACC8u, 0xEB1Bu, 0x2C03u, 0x6BD0u, 0xA3A5u, 0xE476u,
        0x7B68u, 0x3CBBu, 0xF4CEu, 0xB31Du, 0x7405u, 0x33D6u, 0xFBA3u, 0xBC70u,
        0x65B2u, 0x2261u, 0xEA14u, 0xADC7u, 0x6ADFu, 0x2D0Cu, 0xE579u, 0xA2AAu,
        0x46DCu, 0x010Fu, 0xC97Au, 0x8EA9u, 0x49B1u, 0x0E62u, 0xC617u, 0x81C4u,
        0x5806u, 0x1FD5u, 0xD7A0u, 0x9073u, 0x576Bu, 0x10B8u, 0xD8CDu, 0x9F1Eu,
        0xF6D0u, 0xB103u, 0x7976u, 0x3EA5u, 0xF9BDu, 0xBE6Eu, 0x761Bu, 0x31C8u,
        0xE80Au, 0xAFD9u, 0x67ACu, 0x207Fu, 0xE767u, 0xA0B4u, 0x68C1u, 0x2F12u,
        0xCB64u, 0x8CB7u, 0x44C2u, 0x0311u, 0xC409u, 0x83DAu, 0x4BAFu, 0x0C7Cu,
        0xD5BEu, 0x926Du, 0x5A18u, 0x1DCBu, 0xDAD3u, 0x9D00u, 0x5575u, 0x12A6u,
        0x8DB8u, 0xCA6Bu, 0x021Eu, 0x45CDu, 0x82D5u, 0xC506u, 0x0D73u, 0x4AA0u,
        0x9362u, 0xD4B1u, 0x1CC4u, 0x5B17u, 0x9C0Fu, 0xDBDCu, 0x13A9u, 0x547Au,
        0xB00Cu, 0xF7DFu, 0x3FAAu, 0x7879u, 0xBF61u, 0xF8B2u, 0x30C7u, 0x7714u,
        0xAED6u, 0xE905u, 0x2170u, 0x66A3u, 0xA1BBu, 0xE668u, 0x2E1Du, 0x69CEu,
        0xFD81u, 0xBA52u, 0x7227u, 0x35F4u, 0xF2ECu, 0xB53Fu, 0x7D4Au, 0x3A99u,
        0xE35Bu, 0xA488u, 0x6CFDu, 0x2B2Eu, 0xEC36u, 0xABE5u, 0x6390u, 0x2443u,
        0xC035u, 0x87E6u, 0x4F93u, 0x0840u, 0xCF58u, 0x888Bu, 0x40FEu, 0x072Du,
        0xDEEFu, 0x993Cu, 0x5149u, 0x169Au, 0xD182u, 0x9651u, 0x5E24u, 0x19F7u,
        0x86E9u, 0xC13Au, 0x094Fu, 0x4E9Cu, 0x8984u, 0xCE57u, 0x0622u, 0x41F1u,
        0x9833u, 0xDFE0u, 0x1795u, 0x5046u, 0x975Eu, 0xD08Du, 0x18F8u, 0x5F2Bu,
        0xBB5Du, 0xFC8Eu, 0x34FBu, 0x7328u, 0xB430u, 0xF3E3u, 0x3B96u, 0x7C45u,
        0xA587u, 0xE254u, 0x2A21u, 0x6DF2u, 0xAAEAu, 0xED39u, 0x254Cu, 0x629Fu,
        0x0B51u, 0x4C82u, 0x84F7u, 0xC324u, 0x043Cu, 0x43EFu, 0x8B9Au, 0xCC49u,
        0x158Bu, 0x5258u, 0x9A2Du, 0xDDFEu, 0x1AE6u, 0x5D35u, 0x9540u, 0xD293u,
        0x36E5u, 0x7136u, 0xB943u, 0xFE90u, 0x3988u, 0x7E5Bu, 0xB62Eu, 0xF1FDu,
        0x283Fu, 0x6FECu, 0xA799u, 0xE04Au, 0x2752u, 0x6081u, 0xA8F4u, 0xEF27u,
        0x7039u, 0x37EAu, 0xFF9Fu, 0xB84Cu, 0x7F54u, 0x3887u, 0xF0F2u, 0xB721u,
        0x6EE3u, 0x2930u, 0xE145u, 0xA696u, 0x618Eu, 0x265Du, 0xEE28u, 0xA9FBu,
        0x4D8Du, 0x0A5Eu, 0xC22Bu, 0x85F8u, 0x42E0u, 0x0533u, 0xCD46u, 0x8A95u,
        0x5357u, 0x1484u, 0xDCF1u, 0x9B22u, 0x5C3Au, 0x1BE9u, 0xD39Cu, 0x944Fu
    }
#endif
};

uint16_t gcu_crc16_update(uint16_t crc, const uint8_t *data, size_t len)
{
    return crc16_msb_first(crc, data, len, CRC_TABLES);
}

uint16_t gcu_crc16(const uint8_t *data, size_t len)
{
    return gcu_crc16_update(GCU_CRC16_INIT, data, len);
}


/* ==== Protocol V0.2 (version byte 2, document V2.0.6) ==================================== */

/* ---- Enum membership (command parameters) ------------------------------- */

static bool is_on_off(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x01:
        return true;
    default:
        return false;
    }
}

static bool is_track_action(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x01:
        return true;
    default:
        return false;
    }
}

static bool is_osd_coord_source(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x01:
        return true;
    default:
        return false;
    }
}

static bool is_image_reverse_mode(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x01:
        return true;
    default:
        return false;
    }
}

static bool is_night_vision_mode(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x01:
    case 0x02:
        return true;
    default:
        return false;
    }
}

static bool is_isotherm_mode(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x01:
        return true;
    default:
        return false;
    }
}

static bool is_ranging_mode(uint8_t v)
{
    switch (v) {
    case 0x00:
    case 0x02:
        return true;
    default:
        return false;
    }
}

/* ---- Bitfields ---------------------------------------------------------- */

static void unpack_host_main_status(uint8_t raw, gcu_host_main_status *out)
{
    out->ins_valid = (uint8_t)((unsigned)raw & 0x01u);
    out->reserved_b1 = (uint8_t)(((unsigned)raw >> 1) & 0x01u);
    out->control_valid = (uint8_t)(((unsigned)raw >> 2) & 0x01u);
    out->reserved_b3_7 = (uint8_t)(((unsigned)raw >> 3) & 0x1Fu);
}

static bool pack_host_main_status(const gcu_host_main_status *in, uint8_t *raw)
{
    if (in->ins_valid > 1
        || in->reserved_b1 > 1
        || in->control_valid > 1
        || in->reserved_b3_7 > 31) {
        return false;
    }
    *raw = (uint8_t)((unsigned)in->ins_valid
        | ((unsigned)in->reserved_b1 << 1)
        | ((unsigned)in->control_valid << 2)
        | ((unsigned)in->reserved_b3_7 << 3));
    return true;
}

static void unpack_gcu_main_pod_status(uint16_t raw, gcu_gcu_main_pod_status *out)
{
    out->tracking_success = (uint8_t)((unsigned)raw & 0x01u);
    out->reserved_b1_6 = (uint8_t)(((unsigned)raw >> 1) & 0x3Fu);
    out->range_valid = (uint8_t)(((unsigned)raw >> 7) & 0x01u);
    out->ranging_on = (uint8_t)(((unsigned)raw >> 8) & 0x01u);
    out->night_vision_on = (uint8_t)(((unsigned)raw >> 9) & 0x01u);
    out->lighting_on = (uint8_t)(((unsigned)raw >> 10) & 0x01u);
    out->reserved_b11 = (uint8_t)(((unsigned)raw >> 11) & 0x01u);
    out->upward_power_on = (uint8_t)(((unsigned)raw >> 12) & 0x01u);
    out->reserved_b13_15 = (uint8_t)(((unsigned)raw >> 13) & 0x07u);
}

static bool pack_gcu_main_pod_status(const gcu_gcu_main_pod_status *in, uint16_t *raw)
{
    if (in->tracking_success > 1
        || in->reserved_b1_6 > 63
        || in->range_valid > 1
        || in->ranging_on > 1
        || in->night_vision_on > 1
        || in->lighting_on > 1
        || in->reserved_b11 > 1
        || in->upward_power_on > 1
        || in->reserved_b13_15 > 7) {
        return false;
    }
    *raw = (uint16_t)((unsigned)in->tracking_success
        | ((unsigned)in->reserved_b1_6 << 1)
        | ((unsigned)in->range_valid << 7)
        | ((unsigned)in->ranging_on << 8)
        | ((unsigned)in->night_vision_on << 9)
        | ((unsigned)in->lighting_on << 10)
        | ((unsigned)in->reserved_b11 << 11)
        | ((unsigned)in->upward_power_on << 12)
        | ((unsigned)in->reserved_b13_15 << 13));
    return true;
}

static void unpack_gcu_sub_error_code(uint16_t raw, gcu_gcu_sub_error_code *out)
{
    out->reserved_b0_6 = (uint8_t)((unsigned)raw & 0x7Fu);
    out->pod_hw_error = (uint8_t)(((unsigned)raw >> 7) & 0x01u);
    out->reserved_b8_12 = (uint8_t)(((unsigned)raw >> 8) & 0x1Fu);
    out->mavlink_freq_anomaly = (uint8_t)(((unsigned)raw >> 13) & 0x01u);
    out->gnss_unpositioned = (uint8_t)(((unsigned)raw >> 14) & 0x01u);
    out->gcu_hw_error = (uint8_t)(((unsigned)raw >> 15) & 0x01u);
}

static bool pack_gcu_sub_error_code(const gcu_gcu_sub_error_code *in, uint16_t *raw)
{
    if (in->reserved_b0_6 > 127
        || in->pod_hw_error > 1
        || in->reserved_b8_12 > 31
        || in->mavlink_freq_anomaly > 1
        || in->gnss_unpositioned > 1
        || in->gcu_hw_error > 1) {
        return false;
    }
    *raw = (uint16_t)((unsigned)in->reserved_b0_6
        | ((unsigned)in->pod_hw_error << 7)
        | ((unsigned)in->reserved_b8_12 << 8)
        | ((unsigned)in->mavlink_freq_anomaly << 13)
        | ((unsigned)in->gnss_unpositioned << 14)
        | ((unsigned)in->gcu_hw_error << 15));
    return true;
}

static void unpack_gcu_sub_thermal_status(uint8_t raw, gcu_gcu_sub_thermal_status *out)
{
    out->low_temp_alert = (uint8_t)((unsigned)raw & 0x01u);
    out->high_temp_alert = (uint8_t)(((unsigned)raw >> 1) & 0x01u);
    out->reserved_b2 = (uint8_t)(((unsigned)raw >> 2) & 0x01u);
    out->spot_temp_on = (uint8_t)(((unsigned)raw >> 3) & 0x01u);
    out->isotherm_on = (uint8_t)(((unsigned)raw >> 4) & 0x01u);
    out->temp_alert_on = (uint8_t)(((unsigned)raw >> 5) & 0x01u);
    out->area_temp_on = (uint8_t)(((unsigned)raw >> 6) & 0x01u);
    out->temp_measure_available = (uint8_t)(((unsigned)raw >> 7) & 0x01u);
}

static bool pack_gcu_sub_thermal_status(const gcu_gcu_sub_thermal_status *in, uint8_t *raw)
{
    if (in->low_temp_alert > 1
        || in->high_temp_alert > 1
        || in->reserved_b2 > 1
        || in->spot_temp_on > 1
        || in->isotherm_on > 1
        || in->temp_alert_on > 1
        || in->area_temp_on > 1
        || in->temp_measure_available > 1) {
        return false;
    }
    *raw = (uint8_t)((unsigned)in->low_temp_alert
        | ((unsigned)in->high_temp_alert << 1)
        | ((unsigned)in->reserved_b2 << 2)
        | ((unsigned)in->spot_temp_on << 3)
        | ((unsigned)in->isotherm_on << 4)
        | ((unsigned)in->temp_alert_on << 5)
        | ((unsigned)in->area_temp_on << 6)
        | ((unsigned)in->temp_measure_available << 7));
    return true;
}

static void unpack_gcu_sub_camera_status(uint16_t raw, gcu_gcu_sub_camera_status *out)
{
    out->pip_mode = (uint8_t)((unsigned)raw & 0x07u);
    out->reserved_b3 = (uint8_t)(((unsigned)raw >> 3) & 0x01u);
    out->recording = (uint8_t)(((unsigned)raw >> 4) & 0x01u);
    out->reserved_b5_10 = (uint8_t)(((unsigned)raw >> 5) & 0x3Fu);
    out->image_reverse_off = (uint8_t)(((unsigned)raw >> 11) & 0x01u);
    out->osd_target_coord = (uint8_t)(((unsigned)raw >> 12) & 0x01u);
    out->osd_on = (uint8_t)(((unsigned)raw >> 13) & 0x01u);
    out->digital_zoom_on = (uint8_t)(((unsigned)raw >> 14) & 0x01u);
    out->detection_on = (uint8_t)(((unsigned)raw >> 15) & 0x01u);
}

static bool pack_gcu_sub_camera_status(const gcu_gcu_sub_camera_status *in, uint16_t *raw)
{
    if (in->pip_mode > 7
        || in->reserved_b3 > 1
        || in->recording > 1
        || in->reserved_b5_10 > 63
        || in->image_reverse_off > 1
        || in->osd_target_coord > 1
        || in->osd_on > 1
        || in->digital_zoom_on > 1
        || in->detection_on > 1) {
        return false;
    }
    *raw = (uint16_t)((unsigned)in->pip_mode
        | ((unsigned)in->reserved_b3 << 3)
        | ((unsigned)in->recording << 4)
        | ((unsigned)in->reserved_b5_10 << 5)
        | ((unsigned)in->image_reverse_off << 11)
        | ((unsigned)in->osd_target_coord << 12)
        | ((unsigned)in->osd_on << 13)
        | ((unsigned)in->digital_zoom_on << 14)
        | ((unsigned)in->detection_on << 15));
    return true;
}

/* ---- Frames (offsets are absolute packet offsets) ----------------------- */

/* unpack_*: inline, since a decode is mostly these loads and stores (and the CRC). */
static inline void unpack_host_main(const uint8_t *b, gcu_host_main *f)
{
    f->roll_control = s16_of(get_u16(b + 5));
    f->pitch_control = s16_of(get_u16(b + 7));
    f->yaw_control = s16_of(get_u16(b + 9));
    unpack_host_main_status(b[11], &f->status);
    f->carrier_roll = s16_of(get_u16(b + 12));
    f->carrier_pitch = s16_of(get_u16(b + 14));
    f->carrier_yaw = get_u16(b + 16);
    f->carrier_accel_north = s16_of(get_u16(b + 18));
    f->carrier_accel_east = s16_of(get_u16(b + 20));
    f->carrier_accel_up = s16_of(get_u16(b + 22));
    f->carrier_vel_north = s16_of(get_u16(b + 24));
    f->carrier_vel_east = s16_of(get_u16(b + 26));
    f->carrier_vel_up = s16_of(get_u16(b + 28));
    f->sub_request = b[30];
    memcpy(f->reserved_31_36, b + 31, 6);
}

static bool pack_host_main(const gcu_host_main *f, uint8_t *b)
{
    uint8_t bits_status;
    if (!pack_host_main_status(&f->status, &bits_status)) {
        return false;
    }
    put_u16(b + 5, (uint16_t)f->roll_control);
    put_u16(b + 7, (uint16_t)f->pitch_control);
    put_u16(b + 9, (uint16_t)f->yaw_control);
    b[11] = bits_status;
    put_u16(b + 12, (uint16_t)f->carrier_roll);
    put_u16(b + 14, (uint16_t)f->carrier_pitch);
    put_u16(b + 16, f->carrier_yaw);
    put_u16(b + 18, (uint16_t)f->carrier_accel_north);
    put_u16(b + 20, (uint16_t)f->carrier_accel_east);
    put_u16(b + 22, (uint16_t)f->carrier_accel_up);
    put_u16(b + 24, (uint16_t)f->carrier_vel_north);
    put_u16(b + 26, (uint16_t)f->carrier_vel_east);
    put_u16(b + 28, (uint16_t)f->carrier_vel_up);
    b[30] = f->sub_request;
    memcpy(b + 31, f->reserved_31_36, 6);
    return true;
}

static inline void unpack_host_sub(const uint8_t *b, gcu_host_sub *f)
{
    f->header = b[37];
    f->carrier_lon = s32_of(get_u32(b + 38));
    f->carrier_lat = s32_of(get_u32(b + 42));
    f->carrier_alt = s32_of(get_u32(b + 46));
    f->satellites = b[50];
    f->gnss_time_ms = get_u32(b + 51);
    f->gnss_week = s16_of(get_u16(b + 55));
    f->relative_height = s32_of(get_u32(b + 57));
    memcpy(f->reserved_61_68, b + 61, 8);
}

static bool pack_host_sub(const gcu_host_sub *f, uint8_t *b)
{
    b[37] = f->header;
    put_u32(b + 38, (uint32_t)f->carrier_lon);
    put_u32(b + 42, (uint32_t)f->carrier_lat);
    put_u32(b + 46, (uint32_t)f->carrier_alt);
    b[50] = f->satellites;
    put_u32(b + 51, f->gnss_time_ms);
    put_u16(b + 55, (uint16_t)f->gnss_week);
    put_u32(b + 57, (uint32_t)f->relative_height);
    memcpy(b + 61, f->reserved_61_68, 8);
    return true;
}

static inline void unpack_gcu_main(const uint8_t *b, gcu_gcu_main *f)
{
    f->mode = b[5];
    unpack_gcu_main_pod_status(get_u16(b + 6), &f->pod_status);
    f->miss_horizontal = s16_of(get_u16(b + 8));
    f->miss_vertical = s16_of(get_u16(b + 10));
    f->rel_angle_x = s16_of(get_u16(b + 12));
    f->rel_angle_y = s16_of(get_u16(b + 14));
    f->rel_angle_z = s16_of(get_u16(b + 16));
    f->abs_roll = s16_of(get_u16(b + 18));
    f->abs_pitch = s16_of(get_u16(b + 20));
    f->abs_yaw = get_u16(b + 22);
    f->ang_vel_x = s16_of(get_u16(b + 24));
    f->ang_vel_y = s16_of(get_u16(b + 26));
    f->ang_vel_z = s16_of(get_u16(b + 28));
    memcpy(f->reserved_30_36, b + 30, 7);
}

static bool pack_gcu_main(const gcu_gcu_main *f, uint8_t *b)
{
    uint16_t bits_pod_status;
    if (!pack_gcu_main_pod_status(&f->pod_status, &bits_pod_status)) {
        return false;
    }
    b[5] = f->mode;
    put_u16(b + 6, bits_pod_status);
    put_u16(b + 8, (uint16_t)f->miss_horizontal);
    put_u16(b + 10, (uint16_t)f->miss_vertical);
    put_u16(b + 12, (uint16_t)f->rel_angle_x);
    put_u16(b + 14, (uint16_t)f->rel_angle_y);
    put_u16(b + 16, (uint16_t)f->rel_angle_z);
    put_u16(b + 18, (uint16_t)f->abs_roll);
    put_u16(b + 20, (uint16_t)f->abs_pitch);
    put_u16(b + 22, f->abs_yaw);
    put_u16(b + 24, (uint16_t)f->ang_vel_x);
    put_u16(b + 26, (uint16_t)f->ang_vel_y);
    put_u16(b + 28, (uint16_t)f->ang_vel_z);
    memcpy(b + 30, f->reserved_30_36, 7);
    return true;
}

static inline void unpack_gcu_sub(const uint8_t *b, gcu_gcu_sub *f)
{
    f->header = b[37];
    f->hw_version = b[38];
    f->fw_version = b[39];
    f->pod_code = b[40];
    unpack_gcu_sub_error_code(get_u16(b + 41), &f->error_code);
    f->target_distance = s32_of(get_u32(b + 43));
    f->target_lon = s32_of(get_u32(b + 47));
    f->target_lat = s32_of(get_u32(b + 51));
    f->target_alt = s32_of(get_u32(b + 55));
    f->zoom_cam1 = get_u16(b + 59);
    f->zoom_cam2 = get_u16(b + 61);
    unpack_gcu_sub_thermal_status(b[63], &f->thermal_status);
    unpack_gcu_sub_camera_status(get_u16(b + 64), &f->camera_status);
    f->time_zone = s8_of(b[66]);
    memcpy(f->reserved_67_68, b + 67, 2);
}

static bool pack_gcu_sub(const gcu_gcu_sub *f, uint8_t *b)
{
    uint16_t bits_error_code;
    uint8_t bits_thermal_status;
    uint16_t bits_camera_status;
    if (!pack_gcu_sub_error_code(&f->error_code, &bits_error_code)) {
        return false;
    }
    if (!pack_gcu_sub_thermal_status(&f->thermal_status, &bits_thermal_status)) {
        return false;
    }
    if (!pack_gcu_sub_camera_status(&f->camera_status, &bits_camera_status)) {
        return false;
    }
    b[37] = f->header;
    b[38] = f->hw_version;
    b[39] = f->fw_version;
    b[40] = f->pod_code;
    put_u16(b + 41, bits_error_code);
    put_u32(b + 43, (uint32_t)f->target_distance);
    put_u32(b + 47, (uint32_t)f->target_lon);
    put_u32(b + 51, (uint32_t)f->target_lat);
    put_u32(b + 55, (uint32_t)f->target_alt);
    put_u16(b + 59, f->zoom_cam1);
    put_u16(b + 61, f->zoom_cam2);
    b[63] = bits_thermal_status;
    put_u16(b + 64, bits_camera_status);
    b[66] = (uint8_t)f->time_zone;
    memcpy(b + 67, f->reserved_67_68, 2);
    return true;
}

/* ---- Commands ----------------------------------------------------------- */

static const command_row COMMANDS[] = {
    {0x00, 0, 0, "null"},
    {0x01, 0, HAS_STATE, "calibration"},
    {0x03, 0, HAS_STATE, "neutral"},
    {0x06, 1, HAS_STATE, "osd_coordinate"},
    {0x07, 1, HAS_STATE, "image_reverse"},
    {0x08, 1, HAS_STATE, "time_zone"},
    {0x10, 0, HAS_STATE, "angle_control"},
    {0x11, 0, HAS_STATE, "head_lock"},
    {0x12, 0, HAS_STATE, "head_follow"},
    {0x13, 0, HAS_STATE, "orthoview"},
    {0x14, 0, HAS_STATE, "euler_control"},
    {0x15, 12, HAS_STATE, "gaze_guide"},
    {0x16, 0, HAS_STATE, "gaze_lock"},
    {0x17, 10, HAS_STATE, "track"},
    {0x1A, 5, HAS_STATE, "click_to_aim"},
    {0x1C, 0, HAS_STATE, "fpv"},
    {0x20, 1, HAS_STATE | FAILED_CAMERAS, "shutter"},
    {0x21, 1, HAS_STATE | FAILED_CAMERAS, "record"},
    {0x22, 1, HAS_STATE | FAILED_CAMERAS, "zoom_in"},
    {0x23, 1, HAS_STATE | FAILED_CAMERAS, "zoom_out"},
    {0x24, 1, HAS_STATE | FAILED_CAMERAS, "zoom_stop"},
    {0x25, 3, HAS_STATE | FAILED_CAMERAS, "zoom_to"},
    {0x26, 1, HAS_STATE, "focus"},
    {0x2A, 2, HAS_STATE, "palette"},
    {0x2B, 2, HAS_STATE, "night_vision"},
    {0x30, 10, HAS_STATE, "area_temp"},
    {0x31, 6, HAS_STATE, "temp_alert"},
    {0x32, 6, HAS_STATE, "isotherm"},
    {0x33, 6, HAS_STATE, "spot_temp"},
    {0x73, 1, HAS_STATE, "osd"},
    {0x74, 1, HAS_STATE, "pip"},
    {0x75, 1, HAS_STATE, "detection"},
    {0x76, 1, HAS_STATE, "digital_zoom"},
    {0x80, 1, HAS_STATE, "lighting"},
    {0x81, 1, HAS_STATE, "ranging"}
};

static const command_row *find_command(uint8_t order)
{
    return find_row(COMMANDS, sizeof COMMANDS / sizeof COMMANDS[0], order);
}

static const state_row STATES[] = {
    {0x01, 0x00, "success"},
    {0x01, 0x01, "fail"},
    {0x01, 0x02, "operating"},
    {0x03, 0x00, "success"},
    {0x03, 0x01, "fail"},
    {0x06, 0x00, "success"},
    {0x06, 0x01, "fail"},
    {0x07, 0x00, "success"},
    {0x07, 0x01, "fail"},
    {0x08, 0x00, "success"},
    {0x08, 0x01, "fail"},
    {0x10, 0x00, "success"},
    {0x10, 0x01, "fail"},
    {0x11, 0x00, "success"},
    {0x11, 0x01, "fail"},
    {0x12, 0x00, "success"},
    {0x12, 0x01, "fail"},
    {0x13, 0x00, "success"},
    {0x13, 0x01, "fail"},
    {0x14, 0x00, "success"},
    {0x14, 0x01, "fail"},
    {0x15, 0x00, "success"},
    {0x15, 0x01, "fail"},
    {0x16, 0x00, "success"},
    {0x16, 0x01, "fail"},
    {0x17, 0x00, "success"},
    {0x17, 0x01, "fail"},
    {0x1A, 0x00, "success"},
    {0x1A, 0x01, "fail"},
    {0x1C, 0x00, "success"},
    {0x1C, 0x01, "fail"},
    {0x20, 0x00, "success"},
    {0x21, 0x00, "success"},
    {0x22, 0x00, "success"},
    {0x23, 0x00, "success"},
    {0x24, 0x00, "success"},
    {0x25, 0x00, "success"},
    {0x26, 0x00, "success"},
    {0x26, 0x01, "fail"},
    {0x2A, 0x00, "success"},
    {0x2A, 0x02, "fail"},
    {0x2B, 0x00, "success"},
    {0x2B, 0x01, "fail"},
    {0x30, 0x00, "success"},
    {0x30, 0x02, "fail"},
    {0x31, 0x00, "success"},
    {0x31, 0x02, "fail"},
    {0x32, 0x00, "success"},
    {0x32, 0x02, "fail"},
    {0x33, 0x00, "success"},
    {0x33, 0x02, "fail"},
    {0x73, 0x00, "success"},
    {0x73, 0x01, "fail"},
    {0x74, 0x00, "success"},
    {0x74, 0x01, "fail"},
    {0x75, 0x00, "success"},
    {0x75, 0x01, "fail"},
    {0x76, 0x00, "success"},
    {0x76, 0x01, "fail"},
    {0x80, 0x00, "success"},
    {0x80, 0x01, "fail"},
    {0x81, 0x00, "success"},
    {0x81, 0x01, "fail"},
};

static const state_row *find_state(uint8_t order, uint8_t state)
{
    return find_state_row(STATES, sizeof STATES / sizeof STATES[0], order, state);
}

/* osd_coordinate: the ranges and enums of its parameters. */
static bool valid_osd_coordinate(const gcu_osd_coordinate_params *p)
{
    return is_osd_coord_source(p->coord);
}

/* osd_coordinate (order 0x06): its 1 parameter byte at d, checked before anything is written. */
static int encode_osd_coordinate(const gcu_osd_coordinate_params *p, uint8_t *d)
{
    if (!valid_osd_coordinate(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->coord;
    return GCU_OK;
}

static int decode_osd_coordinate(const uint8_t *d, gcu_osd_coordinate_params *p)
{
    p->coord = d[0];
    return valid_osd_coordinate(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* image_reverse: the ranges and enums of its parameters. */
static bool valid_image_reverse(const gcu_image_reverse_params *p)
{
    return is_image_reverse_mode(p->reverse);
}

/* image_reverse (order 0x07): its 1 parameter byte at d, checked before anything is written. */
static int encode_image_reverse(const gcu_image_reverse_params *p, uint8_t *d)
{
    if (!valid_image_reverse(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->reverse;
    return GCU_OK;
}

static int decode_image_reverse(const uint8_t *d, gcu_image_reverse_params *p)
{
    p->reverse = d[0];
    return valid_image_reverse(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* time_zone (order 0x08): its 1 parameter byte at d, checked before anything is written. */
static int encode_time_zone(const gcu_time_zone_params *p, uint8_t *d)
{
    d[0] = (uint8_t)p->zone;
    return GCU_OK;
}

static int decode_time_zone(const uint8_t *d, gcu_time_zone_params *p)
{
    p->zone = s8_of(d[0]);
    return GCU_OK;
}

/* gaze_guide (order 0x15): its 12 parameter bytes at d, checked before anything is written. */
static int encode_gaze_guide(const gcu_gaze_guide_params *p, uint8_t *d)
{
    put_u32(d, (uint32_t)p->lon);
    put_u32(d + 4, (uint32_t)p->lat);
    put_u32(d + 8, (uint32_t)p->alt);
    return GCU_OK;
}

static int decode_gaze_guide(const uint8_t *d, gcu_gaze_guide_params *p)
{
    p->lon = s32_of(get_u32(d));
    p->lat = s32_of(get_u32(d + 4));
    p->alt = s32_of(get_u32(d + 8));
    return GCU_OK;
}

/* track: the ranges and enums of its parameters. */
static bool valid_track(const gcu_track_params *p)
{
    return is_track_action(p->action)
        && p->x0 <= 10000
        && p->y0 <= 10000
        && p->x1 <= 10000
        && p->y1 <= 10000;
}

/* track (order 0x17): its 10 parameter bytes at d, checked before anything is written. */
static int encode_track(const gcu_track_params *p, uint8_t *d)
{
    if (!valid_track(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x01;
    d[1] = p->action;
    put_u16(d + 2, p->x0);
    put_u16(d + 4, p->y0);
    put_u16(d + 6, p->x1);
    put_u16(d + 8, p->y1);
    return GCU_OK;
}

static int decode_track(const uint8_t *d, gcu_track_params *p)
{
    if (d[0] != 0x01) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->action = d[1];
    p->x0 = get_u16(d + 2);
    p->y0 = get_u16(d + 4);
    p->x1 = get_u16(d + 6);
    p->y1 = get_u16(d + 8);
    return valid_track(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* click_to_aim: the ranges and enums of its parameters. */
static bool valid_click_to_aim(const gcu_click_to_aim_params *p)
{
    return p->x <= 10000
        && p->y <= 10000;
}

/* click_to_aim (order 0x1A): its 5 parameter bytes at d, checked before anything is written. */
static int encode_click_to_aim(const gcu_click_to_aim_params *p, uint8_t *d)
{
    if (!valid_click_to_aim(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x01;
    put_u16(d + 1, p->x);
    put_u16(d + 3, p->y);
    return GCU_OK;
}

static int decode_click_to_aim(const uint8_t *d, gcu_click_to_aim_params *p)
{
    if (d[0] != 0x01) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->x = get_u16(d + 1);
    p->y = get_u16(d + 3);
    return valid_click_to_aim(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* shutter (order 0x20): its 1 parameter byte at d, checked before anything is written. */
static int encode_shutter(const gcu_shutter_params *p, uint8_t *d)
{
    d[0] = p->cameras;
    return GCU_OK;
}

static int decode_shutter(const uint8_t *d, gcu_shutter_params *p)
{
    p->cameras = d[0];
    return GCU_OK;
}

/* record (order 0x21): its 1 parameter byte at d, checked before anything is written. */
static int encode_record(const gcu_record_params *p, uint8_t *d)
{
    d[0] = p->cameras;
    return GCU_OK;
}

static int decode_record(const uint8_t *d, gcu_record_params *p)
{
    p->cameras = d[0];
    return GCU_OK;
}

/* zoom_in (order 0x22): its 1 parameter byte at d, checked before anything is written. */
static int encode_zoom_in(const gcu_zoom_in_params *p, uint8_t *d)
{
    d[0] = p->cameras;
    return GCU_OK;
}

static int decode_zoom_in(const uint8_t *d, gcu_zoom_in_params *p)
{
    p->cameras = d[0];
    return GCU_OK;
}

/* zoom_out (order 0x23): its 1 parameter byte at d, checked before anything is written. */
static int encode_zoom_out(const gcu_zoom_out_params *p, uint8_t *d)
{
    d[0] = p->cameras;
    return GCU_OK;
}

static int decode_zoom_out(const uint8_t *d, gcu_zoom_out_params *p)
{
    p->cameras = d[0];
    return GCU_OK;
}

/* zoom_stop (order 0x24): its 1 parameter byte at d, checked before anything is written. */
static int encode_zoom_stop(const gcu_zoom_stop_params *p, uint8_t *d)
{
    d[0] = p->cameras;
    return GCU_OK;
}

static int decode_zoom_stop(const uint8_t *d, gcu_zoom_stop_params *p)
{
    p->cameras = d[0];
    return GCU_OK;
}

/* zoom_to: the ranges and enums of its parameters. */
static bool valid_zoom_to(const gcu_zoom_to_params *p)
{
    return ((p->zoom <= -10) || (p->zoom >= 1 && p->zoom <= 10000));
}

/* zoom_to (order 0x25): its 3 parameter bytes at d, checked before anything is written. */
static int encode_zoom_to(const gcu_zoom_to_params *p, uint8_t *d)
{
    if (!valid_zoom_to(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->cameras;
    put_u16(d + 1, (uint16_t)p->zoom);
    return GCU_OK;
}

static int decode_zoom_to(const uint8_t *d, gcu_zoom_to_params *p)
{
    p->cameras = d[0];
    p->zoom = s16_of(get_u16(d + 1));
    return valid_zoom_to(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* focus (order 0x26): its 1 parameter byte at d, checked before anything is written. */
static int encode_focus(uint8_t *d)
{
    d[0] = 0x01;
    return GCU_OK;
}

static int decode_focus(const uint8_t *d)
{
    if (d[0] != 0x01) {
        return GCU_ERR_BAD_PARAMS;
    }
    return GCU_OK;
}

/* palette: the ranges and enums of its parameters. */
static bool valid_palette(const gcu_palette_params *p)
{
    return p->palette <= 10;
}

/* palette (order 0x2A): its 2 parameter bytes at d, checked before anything is written. */
static int encode_palette(const gcu_palette_params *p, uint8_t *d)
{
    if (!valid_palette(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x02;
    d[1] = p->palette;
    return GCU_OK;
}

static int decode_palette(const uint8_t *d, gcu_palette_params *p)
{
    if (d[0] != 0x02) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->palette = d[1];
    return valid_palette(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* night_vision: the ranges and enums of its parameters. */
static bool valid_night_vision(const gcu_night_vision_params *p)
{
    return is_night_vision_mode(p->mode);
}

/* night_vision (order 0x2B): its 2 parameter bytes at d, checked before anything is written. */
static int encode_night_vision(const gcu_night_vision_params *p, uint8_t *d)
{
    if (!valid_night_vision(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x01;
    d[1] = p->mode;
    return GCU_OK;
}

static int decode_night_vision(const uint8_t *d, gcu_night_vision_params *p)
{
    if (d[0] != 0x01) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->mode = d[1];
    return valid_night_vision(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* area_temp: the ranges and enums of its parameters. */
static bool valid_area_temp(const gcu_area_temp_params *p)
{
    return is_on_off(p->action)
        && p->x0 <= 10000
        && p->y0 <= 10000
        && p->x1 <= 10000
        && p->y1 <= 10000;
}

/* area_temp (order 0x30): its 10 parameter bytes at d, checked before anything is written. */
static int encode_area_temp(const gcu_area_temp_params *p, uint8_t *d)
{
    if (!valid_area_temp(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x02;
    d[1] = p->action;
    put_u16(d + 2, p->x0);
    put_u16(d + 4, p->y0);
    put_u16(d + 6, p->x1);
    put_u16(d + 8, p->y1);
    return GCU_OK;
}

static int decode_area_temp(const uint8_t *d, gcu_area_temp_params *p)
{
    if (d[0] != 0x02) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->action = d[1];
    p->x0 = get_u16(d + 2);
    p->y0 = get_u16(d + 4);
    p->x1 = get_u16(d + 6);
    p->y1 = get_u16(d + 8);
    return valid_area_temp(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* temp_alert: the ranges and enums of its parameters. */
static bool valid_temp_alert(const gcu_temp_alert_params *p)
{
    return is_on_off(p->action);
}

/* temp_alert (order 0x31): its 6 parameter bytes at d, checked before anything is written. */
static int encode_temp_alert(const gcu_temp_alert_params *p, uint8_t *d)
{
    if (!valid_temp_alert(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x02;
    d[1] = p->action;
    put_u16(d + 2, (uint16_t)p->high);
    put_u16(d + 4, (uint16_t)p->low);
    return GCU_OK;
}

static int decode_temp_alert(const uint8_t *d, gcu_temp_alert_params *p)
{
    if (d[0] != 0x02) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->action = d[1];
    p->high = s16_of(get_u16(d + 2));
    p->low = s16_of(get_u16(d + 4));
    return valid_temp_alert(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* isotherm: the ranges and enums of its parameters. */
static bool valid_isotherm(const gcu_isotherm_params *p)
{
    return is_isotherm_mode(p->mode);
}

/* isotherm (order 0x32): its 6 parameter bytes at d, checked before anything is written. */
static int encode_isotherm(const gcu_isotherm_params *p, uint8_t *d)
{
    if (!valid_isotherm(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x02;
    d[1] = p->mode;
    put_u16(d + 2, (uint16_t)p->high);
    put_u16(d + 4, (uint16_t)p->low);
    return GCU_OK;
}

static int decode_isotherm(const uint8_t *d, gcu_isotherm_params *p)
{
    if (d[0] != 0x02) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->mode = d[1];
    p->high = s16_of(get_u16(d + 2));
    p->low = s16_of(get_u16(d + 4));
    return valid_isotherm(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* spot_temp: the ranges and enums of its parameters. */
static bool valid_spot_temp(const gcu_spot_temp_params *p)
{
    return is_on_off(p->action)
        && p->x <= 10000
        && p->y <= 10000;
}

/* spot_temp (order 0x33): its 6 parameter bytes at d, checked before anything is written. */
static int encode_spot_temp(const gcu_spot_temp_params *p, uint8_t *d)
{
    if (!valid_spot_temp(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x02;
    d[1] = p->action;
    put_u16(d + 2, p->x);
    put_u16(d + 4, p->y);
    return GCU_OK;
}

static int decode_spot_temp(const uint8_t *d, gcu_spot_temp_params *p)
{
    if (d[0] != 0x02) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->action = d[1];
    p->x = get_u16(d + 2);
    p->y = get_u16(d + 4);
    return valid_spot_temp(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* osd: the ranges and enums of its parameters. */
static bool valid_osd(const gcu_osd_params *p)
{
    return is_on_off(p->display);
}

/* osd (order 0x73): its 1 parameter byte at d, checked before anything is written. */
static int encode_osd(const gcu_osd_params *p, uint8_t *d)
{
    if (!valid_osd(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->display;
    return GCU_OK;
}

static int decode_osd(const uint8_t *d, gcu_osd_params *p)
{
    p->display = d[0];
    return valid_osd(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* pip: the ranges and enums of its parameters. */
static bool valid_pip(const gcu_pip_params *p)
{
    return p->mode <= 4;
}

/* pip (order 0x74): its 1 parameter byte at d, checked before anything is written. */
static int encode_pip(const gcu_pip_params *p, uint8_t *d)
{
    if (!valid_pip(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->mode;
    return GCU_OK;
}

static int decode_pip(const uint8_t *d, gcu_pip_params *p)
{
    p->mode = d[0];
    return valid_pip(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* detection: the ranges and enums of its parameters. */
static bool valid_detection(const gcu_detection_params *p)
{
    return is_on_off(p->enable);
}

/* detection (order 0x75): its 1 parameter byte at d, checked before anything is written. */
static int encode_detection(const gcu_detection_params *p, uint8_t *d)
{
    if (!valid_detection(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->enable;
    return GCU_OK;
}

static int decode_detection(const uint8_t *d, gcu_detection_params *p)
{
    p->enable = d[0];
    return valid_detection(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* digital_zoom: the ranges and enums of its parameters. */
static bool valid_digital_zoom(const gcu_digital_zoom_params *p)
{
    return is_on_off(p->enable);
}

/* digital_zoom (order 0x76): its 1 parameter byte at d, checked before anything is written. */
static int encode_digital_zoom(const gcu_digital_zoom_params *p, uint8_t *d)
{
    if (!valid_digital_zoom(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->enable;
    return GCU_OK;
}

static int decode_digital_zoom(const uint8_t *d, gcu_digital_zoom_params *p)
{
    p->enable = d[0];
    return valid_digital_zoom(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* lighting (order 0x80): its 1 parameter byte at d, checked before anything is written. */
static int encode_lighting(const gcu_lighting_params *p, uint8_t *d)
{
    d[0] = p->intensity;
    return GCU_OK;
}

static int decode_lighting(const uint8_t *d, gcu_lighting_params *p)
{
    p->intensity = d[0];
    return GCU_OK;
}

/* ranging: the ranges and enums of its parameters. */
static bool valid_ranging(const gcu_ranging_params *p)
{
    return is_ranging_mode(p->mode);
}

/* ranging (order 0x81): its 1 parameter byte at d, checked before anything is written. */
static int encode_ranging(const gcu_ranging_params *p, uint8_t *d)
{
    if (!valid_ranging(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->mode;
    return GCU_OK;
}

static int decode_ranging(const uint8_t *d, gcu_ranging_params *p)
{
    p->mode = d[0];
    return valid_ranging(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* The bytes of a command's parameters at d (validated before anything is written). */
static int encode_params(const gcu_command *cmd, uint8_t *d)
{
    switch (cmd->order) {
    case GCU_ORDER_OSD_COORDINATE:
        return encode_osd_coordinate(&cmd->params.osd_coordinate, d);
    case GCU_ORDER_IMAGE_REVERSE:
        return encode_image_reverse(&cmd->params.image_reverse, d);
    case GCU_ORDER_TIME_ZONE:
        return encode_time_zone(&cmd->params.time_zone, d);
    case GCU_ORDER_GAZE_GUIDE:
        return encode_gaze_guide(&cmd->params.gaze_guide, d);
    case GCU_ORDER_TRACK:
        return encode_track(&cmd->params.track, d);
    case GCU_ORDER_CLICK_TO_AIM:
        return encode_click_to_aim(&cmd->params.click_to_aim, d);
    case GCU_ORDER_SHUTTER:
        return encode_shutter(&cmd->params.shutter, d);
    case GCU_ORDER_RECORD:
        return encode_record(&cmd->params.record, d);
    case GCU_ORDER_ZOOM_IN:
        return encode_zoom_in(&cmd->params.zoom_in, d);
    case GCU_ORDER_ZOOM_OUT:
        return encode_zoom_out(&cmd->params.zoom_out, d);
    case GCU_ORDER_ZOOM_STOP:
        return encode_zoom_stop(&cmd->params.zoom_stop, d);
    case GCU_ORDER_ZOOM_TO:
        return encode_zoom_to(&cmd->params.zoom_to, d);
    case GCU_ORDER_FOCUS:
        return encode_focus(d);
    case GCU_ORDER_PALETTE:
        return encode_palette(&cmd->params.palette, d);
    case GCU_ORDER_NIGHT_VISION:
        return encode_night_vision(&cmd->params.night_vision, d);
    case GCU_ORDER_AREA_TEMP:
        return encode_area_temp(&cmd->params.area_temp, d);
    case GCU_ORDER_TEMP_ALERT:
        return encode_temp_alert(&cmd->params.temp_alert, d);
    case GCU_ORDER_ISOTHERM:
        return encode_isotherm(&cmd->params.isotherm, d);
    case GCU_ORDER_SPOT_TEMP:
        return encode_spot_temp(&cmd->params.spot_temp, d);
    case GCU_ORDER_OSD:
        return encode_osd(&cmd->params.osd, d);
    case GCU_ORDER_PIP:
        return encode_pip(&cmd->params.pip, d);
    case GCU_ORDER_DETECTION:
        return encode_detection(&cmd->params.detection, d);
    case GCU_ORDER_DIGITAL_ZOOM:
        return encode_digital_zoom(&cmd->params.digital_zoom, d);
    case GCU_ORDER_LIGHTING:
        return encode_lighting(&cmd->params.lighting, d);
    case GCU_ORDER_RANGING:
        return encode_ranging(&cmd->params.ranging, d);
    case GCU_ORDER_NULL:
    case GCU_ORDER_CALIBRATION:
    case GCU_ORDER_NEUTRAL:
    case GCU_ORDER_ANGLE_CONTROL:
    case GCU_ORDER_HEAD_LOCK:
    case GCU_ORDER_HEAD_FOLLOW:
    case GCU_ORDER_ORTHOVIEW:
    case GCU_ORDER_EULER_CONTROL:
    case GCU_ORDER_GAZE_LOCK:
    case GCU_ORDER_FPV:
        return GCU_OK;
    default:
        memcpy(d, cmd->params.raw.data, cmd->params.raw.len);
        return GCU_OK;
    }
}

/* Decode the n parameter bytes at d of `order` into cmd->params. Each defined order's case
 * checks n against its parameter byte count (param_size in COMMANDS): the switch is
 * the only lookup of the order. */
static int decode_params(uint8_t order, const uint8_t *d, size_t n, gcu_command *cmd)
{
    cmd->order = order;
    switch (order) {
    case GCU_ORDER_OSD_COORDINATE:
        return n == 1u ? decode_osd_coordinate(d, &cmd->params.osd_coordinate) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_IMAGE_REVERSE:
        return n == 1u ? decode_image_reverse(d, &cmd->params.image_reverse) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_TIME_ZONE:
        return n == 1u ? decode_time_zone(d, &cmd->params.time_zone) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_GAZE_GUIDE:
        return n == 12u ? decode_gaze_guide(d, &cmd->params.gaze_guide) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_TRACK:
        return n == 10u ? decode_track(d, &cmd->params.track) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_CLICK_TO_AIM:
        return n == 5u ? decode_click_to_aim(d, &cmd->params.click_to_aim) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_SHUTTER:
        return n == 1u ? decode_shutter(d, &cmd->params.shutter) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_RECORD:
        return n == 1u ? decode_record(d, &cmd->params.record) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_ZOOM_IN:
        return n == 1u ? decode_zoom_in(d, &cmd->params.zoom_in) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_ZOOM_OUT:
        return n == 1u ? decode_zoom_out(d, &cmd->params.zoom_out) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_ZOOM_STOP:
        return n == 1u ? decode_zoom_stop(d, &cmd->params.zoom_stop) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_ZOOM_TO:
        return n == 3u ? decode_zoom_to(d, &cmd->params.zoom_to) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_FOCUS:
        return n == 1u ? decode_focus(d) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_PALETTE:
        return n == 2u ? decode_palette(d, &cmd->params.palette) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_NIGHT_VISION:
        return n == 2u ? decode_night_vision(d, &cmd->params.night_vision) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_AREA_TEMP:
        return n == 10u ? decode_area_temp(d, &cmd->params.area_temp) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_TEMP_ALERT:
        return n == 6u ? decode_temp_alert(d, &cmd->params.temp_alert) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_ISOTHERM:
        return n == 6u ? decode_isotherm(d, &cmd->params.isotherm) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_SPOT_TEMP:
        return n == 6u ? decode_spot_temp(d, &cmd->params.spot_temp) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_OSD:
        return n == 1u ? decode_osd(d, &cmd->params.osd) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_PIP:
        return n == 1u ? decode_pip(d, &cmd->params.pip) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_DETECTION:
        return n == 1u ? decode_detection(d, &cmd->params.detection) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_DIGITAL_ZOOM:
        return n == 1u ? decode_digital_zoom(d, &cmd->params.digital_zoom) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_LIGHTING:
        return n == 1u ? decode_lighting(d, &cmd->params.lighting) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_RANGING:
        return n == 1u ? decode_ranging(d, &cmd->params.ranging) : GCU_ERR_BAD_PARAMS;
    case GCU_ORDER_NULL:
    case GCU_ORDER_CALIBRATION:
    case GCU_ORDER_NEUTRAL:
    case GCU_ORDER_ANGLE_CONTROL:
    case GCU_ORDER_HEAD_LOCK:
    case GCU_ORDER_HEAD_FOLLOW:
    case GCU_ORDER_ORTHOVIEW:
    case GCU_ORDER_EULER_CONTROL:
    case GCU_ORDER_GAZE_LOCK:
    case GCU_ORDER_FPV:
        return n == 0u ? GCU_OK : GCU_ERR_BAD_PARAMS;
    default:
        memcpy(cmd->params.raw.data, d, n);
        cmd->params.raw.len = (uint8_t)n;
        return GCU_OK;
    }
}

/* The parameter byte count of a command (param_size in COMMANDS, as a switch: encode's
 * one lookup of the order, without a search), or GCU_ERR_INVALID_VALUE. */
static int command_size(const gcu_command *cmd)
{
    switch (cmd->order) {
    case GCU_ORDER_NULL:
    case GCU_ORDER_CALIBRATION:
    case GCU_ORDER_NEUTRAL:
    case GCU_ORDER_ANGLE_CONTROL:
    case GCU_ORDER_HEAD_LOCK:
    case GCU_ORDER_HEAD_FOLLOW:
    case GCU_ORDER_ORTHOVIEW:
    case GCU_ORDER_EULER_CONTROL:
    case GCU_ORDER_GAZE_LOCK:
    case GCU_ORDER_FPV:
        return 0;
    case GCU_ORDER_OSD_COORDINATE:
    case GCU_ORDER_IMAGE_REVERSE:
    case GCU_ORDER_TIME_ZONE:
    case GCU_ORDER_SHUTTER:
    case GCU_ORDER_RECORD:
    case GCU_ORDER_ZOOM_IN:
    case GCU_ORDER_ZOOM_OUT:
    case GCU_ORDER_ZOOM_STOP:
    case GCU_ORDER_FOCUS:
    case GCU_ORDER_OSD:
    case GCU_ORDER_PIP:
    case GCU_ORDER_DETECTION:
    case GCU_ORDER_DIGITAL_ZOOM:
    case GCU_ORDER_LIGHTING:
    case GCU_ORDER_RANGING:
        return 1;
    case GCU_ORDER_PALETTE:
    case GCU_ORDER_NIGHT_VISION:
        return 2;
    case GCU_ORDER_ZOOM_TO:
        return 3;
    case GCU_ORDER_CLICK_TO_AIM:
        return 5;
    case GCU_ORDER_TEMP_ALERT:
    case GCU_ORDER_ISOTHERM:
    case GCU_ORDER_SPOT_TEMP:
        return 6;
    case GCU_ORDER_TRACK:
    case GCU_ORDER_AREA_TEMP:
        return 10;
    case GCU_ORDER_GAZE_GUIDE:
        return 12;
    default:
        return raw_size(&cmd->params.raw);
    }
}

const char *gcu_command_name(uint8_t order)
{
    const command_row *row = find_command(order);
    return row == NULL ? NULL : row->name;
}

const char *gcu_state_name(uint8_t order, uint8_t state)
{
    return state_name_of(find_command(order), find_state(order, state));
}

uint8_t gcu_failed_cameras(uint8_t order, uint8_t state)
{
    return failed_cameras_of(find_command(order), find_state(order, state), state);
}

/* ---- Packets ------------------------------------------------------------ */

void gcu_host_packet_init(gcu_host_packet *pkt)
{
    if (pkt != NULL) {
        memset(pkt, 0, sizeof *pkt);
        pkt->version = GCU_VERSION;
    }
}

int gcu_encode_host(const gcu_host_packet *pkt, uint8_t *buf, size_t size)
{
    int n;
    size_t length;
    int rc;
    if (pkt == NULL || buf == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    n = command_size(&pkt->command);
    if (n < 0) {
        return n;
    }
    if (pkt->version != GCU_VERSION) {
        return GCU_ERR_INVALID_VALUE;
    }
    length = (size_t)GCU_MIN_LENGTH + (size_t)n;
    if (size < length) {
        return GCU_ERR_BUFFER_TOO_SMALL;
    }
    rc = encode_params(&pkt->command, buf + GCU_PAYLOAD_OFFSET);
    if (rc != GCU_OK) {
        return rc;
    }
    if (!pack_host_main(&pkt->main, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    if (!pkt->has_sub) {
        memset(buf + GCU_SUB_OFFSET, 0, GCU_SUB_SIZE);
    } else if (!pack_host_sub(&pkt->sub, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    finish(buf, GCU_HOST_HEADER_0, GCU_HOST_HEADER_1, length, pkt->version, pkt->command.order);
    return (int)length;
}

/* The fields of a framed host packet of V0.2 (gcu_check_frame passed). */
static int decode_host_body(const uint8_t *data, size_t len, gcu_host_packet *out)
{
    out->version = data[GCU_VERSION_OFFSET];
    unpack_host_main(data, &out->main);
    out->has_sub = any_nonzero(data + GCU_SUB_OFFSET, GCU_SUB_SIZE);
    if (out->has_sub) {
        unpack_host_sub(data, &out->sub);
    } else {
        memset(&out->sub, 0, sizeof out->sub);
    }
    return decode_params(data[GCU_ORDER_OFFSET], data + GCU_PAYLOAD_OFFSET, len - GCU_MIN_LENGTH, &out->command);
}

int gcu_decode_host(const uint8_t *data, size_t len, gcu_host_packet *out)
{
    int rc;
    if (out == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    rc = gcu_check_frame(data, len);
    if (rc != GCU_OK) {
        return rc;
    }
    if (data[0] != GCU_HOST_HEADER_0) {
        return GCU_ERR_BAD_HEADER;
    }
    if (data[GCU_VERSION_OFFSET] != GCU_VERSION) {
        return GCU_ERR_UNSUPPORTED_VERSION;
    }
    return decode_host_body(data, len, out);
}

void gcu_gcu_packet_init(gcu_gcu_packet *pkt)
{
    if (pkt != NULL) {
        memset(pkt, 0, sizeof *pkt);
        pkt->version = GCU_VERSION;
    }
}

int gcu_encode_gcu(const gcu_gcu_packet *pkt, uint8_t *buf, size_t size)
{
    int n;
    size_t length;
    if (pkt == NULL || buf == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    n = feedback_size(find_command(pkt->feedback.order), &pkt->feedback);
    if (n < 0) {
        return n;
    }
    if (pkt->version != GCU_VERSION) {
        return GCU_ERR_INVALID_VALUE;
    }
    length = (size_t)GCU_MIN_LENGTH + (size_t)n;
    if (size < length) {
        return GCU_ERR_BUFFER_TOO_SMALL;
    }
    encode_feedback(&pkt->feedback, buf + GCU_PAYLOAD_OFFSET);
    if (!pack_gcu_main(&pkt->main, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    if (!pkt->has_sub) {
        memset(buf + GCU_SUB_OFFSET, 0, GCU_SUB_SIZE);
    } else if (!pack_gcu_sub(&pkt->sub, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    finish(buf, GCU_GCU_HEADER_0, GCU_GCU_HEADER_1, length, pkt->version, pkt->feedback.order);
    return (int)length;
}

/* The fields of a framed gcu packet of V0.2 (gcu_check_frame passed). */
static int decode_gcu_body(const uint8_t *data, size_t len, gcu_gcu_packet *out)
{
    out->version = data[GCU_VERSION_OFFSET];
    unpack_gcu_main(data, &out->main);
    out->has_sub = any_nonzero(data + GCU_SUB_OFFSET, GCU_SUB_SIZE);
    if (out->has_sub) {
        unpack_gcu_sub(data, &out->sub);
    } else {
        memset(&out->sub, 0, sizeof out->sub);
    }
    return decode_feedback(find_command(data[GCU_ORDER_OFFSET]), data[GCU_ORDER_OFFSET], data + GCU_PAYLOAD_OFFSET, len - GCU_MIN_LENGTH, &out->feedback);
}

int gcu_decode_gcu(const uint8_t *data, size_t len, gcu_gcu_packet *out)
{
    int rc;
    if (out == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    rc = gcu_check_frame(data, len);
    if (rc != GCU_OK) {
        return rc;
    }
    if (data[0] != GCU_GCU_HEADER_0) {
        return GCU_ERR_BAD_HEADER;
    }
    if (data[GCU_VERSION_OFFSET] != GCU_VERSION) {
        return GCU_ERR_UNSUPPORTED_VERSION;
    }
    return decode_gcu_body(data, len, out);
}

/* ---- Pod models and supported commands ---------------------------------- */

const char *gcu_model_name(uint8_t pod_code)
{
    switch (pod_code) {
    case 0:
        return "Z-6A";
    case 2:
        return "Z-6C";
    case 25:
        return "Z-8RB";
    case 26:
        return "Z-8RC";
    case 31:
        return "Z-9B_V3";
    case 40:
        return "D-80AI";
    case 41:
        return "D-90AI";
    case 44:
        return "D-80Pro";
    case 45:
        return "D-90Pro(TA)";
    case 49:
        return "Z-1Pro";
    case 50:
        return "Z-1Mini";
    case 52:
        return "Z-2Mini";
    case 53:
        return "D-125AI(T)";
    case 55:
        return "D-90DE";
    case 57:
        return "D-125AI(V)";
    case 58:
        return "Z-9B_V4(T)";
    case 59:
        return "Z-9B_V4(V)";
    case 60:
        return "D-90Pro(VA)";
    case 61:
        return "D-90Pro(T)";
    case 62:
        return "D-90Pro(V)";
    default:
        return NULL;
    }
}

/* Appendix 8: the pod codes of the table's columns, and for each listed order
 * the set of columns that support it (column i is bit i % 8 of byte i / 8). */
static const uint8_t SUPPORT_MODELS[20] = {0, 2, 25, 26, 31, 40, 41, 44, 45, 49, 50, 52, 53, 55, 57, 58, 59, 60, 61, 62};

typedef struct {
    uint8_t order;
    uint8_t models[3];
} support_row;

static const support_row SUPPORT[] = {
    {0x17, {0x35, 0xFF, 0x03}}, /* track */
    {0x06, {0x00, 0xDF, 0x0F}}, /* osd_coordinate */
    {0x07, {0x00, 0xDF, 0x0F}}, /* image_reverse */
    {0x08, {0x00, 0xDF, 0x0F}}, /* time_zone */
    {0x25, {0xFF, 0xF3, 0x0F}}, /* zoom_to */
    {0x26, {0xFF, 0xF9, 0x0F}}, /* focus */
    {0x2A, {0x50, 0xD1, 0x0F}}, /* palette */
    {0x2B, {0xFF, 0xF1, 0x0F}}, /* night_vision */
    {0x30, {0x00, 0x91, 0x04}}, /* area_temp */
    {0x31, {0x00, 0x91, 0x04}}, /* temp_alert */
    {0x32, {0x00, 0x91, 0x04}}, /* isotherm */
    {0x33, {0x00, 0x91, 0x04}}, /* spot_temp */
    {0x73, {0x60, 0xFF, 0x0F}}, /* osd */
    {0x74, {0x70, 0xF9, 0x0F}}, /* pip */
    {0x75, {0x00, 0xDF, 0x03}}, /* detection */
    {0x76, {0x00, 0xD1, 0x0F}}, /* digital_zoom */
    {0x80, {0xB0, 0x80, 0x01}}, /* lighting */
    {0x81, {0x5C, 0xF1, 0x0F}} /* ranging */
};

bool gcu_supports(uint8_t pod_code, uint8_t order)
{
    size_t i;
    if (find_command(order) == NULL) {
        return false;
    }
    for (i = 0; i < sizeof SUPPORT / sizeof SUPPORT[0]; i++) {
        if (SUPPORT[i].order == order) {
            return supported_in(SUPPORT_MODELS, sizeof SUPPORT_MODELS, SUPPORT[i].models, pod_code);
        }
    }
    return true;
}

/* ==== Protocol V0.1 (version byte 1, document V2.0.2) ==================================== */
#ifndef GCU_NO_V0_1

/* ---- Enum membership (command parameters) ------------------------------- */

/* ---- Bitfields ---------------------------------------------------------- */

/* ---- Frames (offsets are absolute packet offsets) ----------------------- */

/* unpack_*: inline, since a decode is mostly these loads and stores (and the CRC). */
static inline void unpack_v0_1_gcu_main(const uint8_t *b, gcu_v0_1_gcu_main *f)
{
    f->mode = b[5];
    unpack_gcu_main_pod_status(get_u16(b + 6), &f->camera_status);
    f->miss_horizontal = s16_of(get_u16(b + 8));
    f->miss_vertical = s16_of(get_u16(b + 10));
    f->rel_angle_x = s16_of(get_u16(b + 12));
    f->rel_angle_y = s16_of(get_u16(b + 14));
    f->rel_angle_z = s16_of(get_u16(b + 16));
    f->abs_roll = s16_of(get_u16(b + 18));
    f->abs_pitch = s16_of(get_u16(b + 20));
    f->abs_yaw = get_u16(b + 22);
    f->ang_vel_x = s16_of(get_u16(b + 24));
    f->ang_vel_y = s16_of(get_u16(b + 26));
    f->ang_vel_z = s16_of(get_u16(b + 28));
    memcpy(f->reserved_30_36, b + 30, 7);
}

static bool pack_v0_1_gcu_main(const gcu_v0_1_gcu_main *f, uint8_t *b)
{
    uint16_t bits_camera_status;
    if (!pack_gcu_main_pod_status(&f->camera_status, &bits_camera_status)) {
        return false;
    }
    b[5] = f->mode;
    put_u16(b + 6, bits_camera_status);
    put_u16(b + 8, (uint16_t)f->miss_horizontal);
    put_u16(b + 10, (uint16_t)f->miss_vertical);
    put_u16(b + 12, (uint16_t)f->rel_angle_x);
    put_u16(b + 14, (uint16_t)f->rel_angle_y);
    put_u16(b + 16, (uint16_t)f->rel_angle_z);
    put_u16(b + 18, (uint16_t)f->abs_roll);
    put_u16(b + 20, (uint16_t)f->abs_pitch);
    put_u16(b + 22, f->abs_yaw);
    put_u16(b + 24, (uint16_t)f->ang_vel_x);
    put_u16(b + 26, (uint16_t)f->ang_vel_y);
    put_u16(b + 28, (uint16_t)f->ang_vel_z);
    memcpy(b + 30, f->reserved_30_36, 7);
    return true;
}

static inline void unpack_v0_1_gcu_sub(const uint8_t *b, gcu_v0_1_gcu_sub *f)
{
    f->header = b[37];
    f->hw_version = b[38];
    f->fw_version = b[39];
    f->pod_code = b[40];
    memcpy(f->reserved_41_42, b + 41, 2);
    f->target_distance = s32_of(get_u32(b + 43));
    f->target_lon = s32_of(get_u32(b + 47));
    f->target_lat = s32_of(get_u32(b + 51));
    f->target_alt = s32_of(get_u32(b + 55));
    f->zoom_cam1 = get_u16(b + 59);
    f->zoom_cam2 = get_u16(b + 61);
    memcpy(f->reserved_63_68, b + 63, 6);
}

static bool pack_v0_1_gcu_sub(const gcu_v0_1_gcu_sub *f, uint8_t *b)
{
    b[37] = f->header;
    b[38] = f->hw_version;
    b[39] = f->fw_version;
    b[40] = f->pod_code;
    memcpy(b + 41, f->reserved_41_42, 2);
    put_u32(b + 43, (uint32_t)f->target_distance);
    put_u32(b + 47, (uint32_t)f->target_lon);
    put_u32(b + 51, (uint32_t)f->target_lat);
    put_u32(b + 55, (uint32_t)f->target_alt);
    put_u16(b + 59, f->zoom_cam1);
    put_u16(b + 61, f->zoom_cam2);
    memcpy(b + 63, f->reserved_63_68, 6);
    return true;
}

/* ---- Commands ----------------------------------------------------------- */

static const command_row COMMANDS_V0_1[] = {
    {0x00, 0, 0, "null"},
    {0x01, 0, HAS_STATE, "calibration"},
    {0x03, 0, HAS_STATE, "neutral"},
    {0x10, 0, HAS_STATE, "fpv"},
    {0x11, 0, HAS_STATE, "head_lock"},
    {0x12, 0, HAS_STATE, "head_follow"},
    {0x13, 0, HAS_STATE, "orthoview"},
    {0x14, 0, HAS_STATE, "euler_control"},
    {0x15, 12, HAS_STATE, "gaze_guide"},
    {0x16, 0, HAS_STATE, "gaze_lock"},
    {0x17, 10, HAS_STATE, "track"},
    {0x1A, 5, HAS_STATE, "click_to_aim"},
    {0x20, 1, HAS_STATE | FAILED_CAMERAS, "shutter"},
    {0x21, 1, HAS_STATE | FAILED_CAMERAS, "record"},
    {0x22, 1, HAS_STATE | FAILED_CAMERAS, "zoom_in"},
    {0x23, 1, HAS_STATE | FAILED_CAMERAS, "zoom_out"},
    {0x24, 1, HAS_STATE | FAILED_CAMERAS, "zoom_stop"},
    {0x25, 3, HAS_STATE | FAILED_CAMERAS, "zoom_to"},
    {0x26, 1, HAS_STATE, "focus"},
    {0x2A, 2, HAS_STATE, "palette"},
    {0x2B, 2, HAS_STATE, "night_vision"},
    {0x73, 1, HAS_STATE, "osd"},
    {0x74, 1, HAS_STATE, "pip"},
    {0x80, 1, HAS_STATE, "lighting"},
    {0x81, 1, HAS_STATE, "ranging"}
};

static const command_row *find_v0_1_command(uint8_t order)
{
    return find_row(COMMANDS_V0_1, sizeof COMMANDS_V0_1 / sizeof COMMANDS_V0_1[0], order);
}

static const state_row *find_v0_1_state(uint8_t order, uint8_t state)
{
    return find_state(order, state); /* the execution states of V0.2, order by order */
}

/* palette: the ranges and enums of its parameters. */
static bool valid_v0_1_palette(const gcu_v0_1_palette_params *p)
{
    return p->palette <= 100;
}

/* palette (order 0x2A): its 2 parameter bytes at d, checked before anything is written. */
static int encode_v0_1_palette(const gcu_v0_1_palette_params *p, uint8_t *d)
{
    if (!valid_v0_1_palette(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = 0x02;
    d[1] = p->palette;
    return GCU_OK;
}

static int decode_v0_1_palette(const uint8_t *d, gcu_v0_1_palette_params *p)
{
    if (d[0] != 0x02) {
        return GCU_ERR_BAD_PARAMS;
    }
    p->palette = d[1];
    return valid_v0_1_palette(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* pip: the ranges and enums of its parameters. */
static bool valid_v0_1_pip(const gcu_v0_1_pip_params *p)
{
    return p->mode <= 0;
}

/* pip (order 0x74): its 1 parameter byte at d, checked before anything is written. */
static int encode_v0_1_pip(const gcu_v0_1_pip_params *p, uint8_t *d)
{
    if (!valid_v0_1_pip(p)) {
        return GCU_ERR_INVALID_VALUE;
    }
    d[0] = p->mode;
    return GCU_OK;
}

static int decode_v0_1_pip(const uint8_t *d, gcu_v0_1_pip_params *p)
{
    p->mode = d[0];
    return valid_v0_1_pip(p) ? GCU_OK : GCU_ERR_BAD_PARAMS;
}

/* The bytes of a command's parameters at d (validated before anything is written). */
static int encode_v0_1_params(const gcu_v0_1_command *cmd, uint8_t *d)
{
    switch (cmd->order) {
    case GCU_V0_1_ORDER_GAZE_GUIDE:
        return encode_gaze_guide(&cmd->params.gaze_guide, d);
    case GCU_V0_1_ORDER_TRACK:
        return encode_track(&cmd->params.track, d);
    case GCU_V0_1_ORDER_CLICK_TO_AIM:
        return encode_click_to_aim(&cmd->params.click_to_aim, d);
    case GCU_V0_1_ORDER_SHUTTER:
        return encode_shutter(&cmd->params.shutter, d);
    case GCU_V0_1_ORDER_RECORD:
        return encode_record(&cmd->params.record, d);
    case GCU_V0_1_ORDER_ZOOM_IN:
        return encode_zoom_in(&cmd->params.zoom_in, d);
    case GCU_V0_1_ORDER_ZOOM_OUT:
        return encode_zoom_out(&cmd->params.zoom_out, d);
    case GCU_V0_1_ORDER_ZOOM_STOP:
        return encode_zoom_stop(&cmd->params.zoom_stop, d);
    case GCU_V0_1_ORDER_ZOOM_TO:
        return encode_zoom_to(&cmd->params.zoom_to, d);
    case GCU_V0_1_ORDER_FOCUS:
        return encode_focus(d);
    case GCU_V0_1_ORDER_PALETTE:
        return encode_v0_1_palette(&cmd->params.palette, d);
    case GCU_V0_1_ORDER_NIGHT_VISION:
        return encode_night_vision(&cmd->params.night_vision, d);
    case GCU_V0_1_ORDER_OSD:
        return encode_osd(&cmd->params.osd, d);
    case GCU_V0_1_ORDER_PIP:
        return encode_v0_1_pip(&cmd->params.pip, d);
    case GCU_V0_1_ORDER_LIGHTING:
        return encode_lighting(&cmd->params.lighting, d);
    case GCU_V0_1_ORDER_RANGING:
        return encode_ranging(&cmd->params.ranging, d);
    case GCU_V0_1_ORDER_NULL:
    case GCU_V0_1_ORDER_CALIBRATION:
    case GCU_V0_1_ORDER_NEUTRAL:
    case GCU_V0_1_ORDER_FPV:
    case GCU_V0_1_ORDER_HEAD_LOCK:
    case GCU_V0_1_ORDER_HEAD_FOLLOW:
    case GCU_V0_1_ORDER_ORTHOVIEW:
    case GCU_V0_1_ORDER_EULER_CONTROL:
    case GCU_V0_1_ORDER_GAZE_LOCK:
        return GCU_OK;
    default:
        memcpy(d, cmd->params.raw.data, cmd->params.raw.len);
        return GCU_OK;
    }
}

/* Decode the n parameter bytes at d of `order` into cmd->params. Each defined order's case
 * checks n against its parameter byte count (param_size in COMMANDS_V0_1): the switch is
 * the only lookup of the order. */
static int decode_v0_1_params(uint8_t order, const uint8_t *d, size_t n, gcu_v0_1_command *cmd)
{
    cmd->order = order;
    switch (order) {
    case GCU_V0_1_ORDER_GAZE_GUIDE:
        return n == 12u ? decode_gaze_guide(d, &cmd->params.gaze_guide) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_TRACK:
        return n == 10u ? decode_track(d, &cmd->params.track) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_CLICK_TO_AIM:
        return n == 5u ? decode_click_to_aim(d, &cmd->params.click_to_aim) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_SHUTTER:
        return n == 1u ? decode_shutter(d, &cmd->params.shutter) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_RECORD:
        return n == 1u ? decode_record(d, &cmd->params.record) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_ZOOM_IN:
        return n == 1u ? decode_zoom_in(d, &cmd->params.zoom_in) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_ZOOM_OUT:
        return n == 1u ? decode_zoom_out(d, &cmd->params.zoom_out) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_ZOOM_STOP:
        return n == 1u ? decode_zoom_stop(d, &cmd->params.zoom_stop) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_ZOOM_TO:
        return n == 3u ? decode_zoom_to(d, &cmd->params.zoom_to) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_FOCUS:
        return n == 1u ? decode_focus(d) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_PALETTE:
        return n == 2u ? decode_v0_1_palette(d, &cmd->params.palette) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_NIGHT_VISION:
        return n == 2u ? decode_night_vision(d, &cmd->params.night_vision) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_OSD:
        return n == 1u ? decode_osd(d, &cmd->params.osd) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_PIP:
        return n == 1u ? decode_v0_1_pip(d, &cmd->params.pip) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_LIGHTING:
        return n == 1u ? decode_lighting(d, &cmd->params.lighting) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_RANGING:
        return n == 1u ? decode_ranging(d, &cmd->params.ranging) : GCU_ERR_BAD_PARAMS;
    case GCU_V0_1_ORDER_NULL:
    case GCU_V0_1_ORDER_CALIBRATION:
    case GCU_V0_1_ORDER_NEUTRAL:
    case GCU_V0_1_ORDER_FPV:
    case GCU_V0_1_ORDER_HEAD_LOCK:
    case GCU_V0_1_ORDER_HEAD_FOLLOW:
    case GCU_V0_1_ORDER_ORTHOVIEW:
    case GCU_V0_1_ORDER_EULER_CONTROL:
    case GCU_V0_1_ORDER_GAZE_LOCK:
        return n == 0u ? GCU_OK : GCU_ERR_BAD_PARAMS;
    default:
        memcpy(cmd->params.raw.data, d, n);
        cmd->params.raw.len = (uint8_t)n;
        return GCU_OK;
    }
}

/* The parameter byte count of a command (param_size in COMMANDS_V0_1, as a switch: encode's
 * one lookup of the order, without a search), or GCU_ERR_INVALID_VALUE. */
static int v0_1_command_size(const gcu_v0_1_command *cmd)
{
    switch (cmd->order) {
    case GCU_V0_1_ORDER_NULL:
    case GCU_V0_1_ORDER_CALIBRATION:
    case GCU_V0_1_ORDER_NEUTRAL:
    case GCU_V0_1_ORDER_FPV:
    case GCU_V0_1_ORDER_HEAD_LOCK:
    case GCU_V0_1_ORDER_HEAD_FOLLOW:
    case GCU_V0_1_ORDER_ORTHOVIEW:
    case GCU_V0_1_ORDER_EULER_CONTROL:
    case GCU_V0_1_ORDER_GAZE_LOCK:
        return 0;
    case GCU_V0_1_ORDER_SHUTTER:
    case GCU_V0_1_ORDER_RECORD:
    case GCU_V0_1_ORDER_ZOOM_IN:
    case GCU_V0_1_ORDER_ZOOM_OUT:
    case GCU_V0_1_ORDER_ZOOM_STOP:
    case GCU_V0_1_ORDER_FOCUS:
    case GCU_V0_1_ORDER_OSD:
    case GCU_V0_1_ORDER_PIP:
    case GCU_V0_1_ORDER_LIGHTING:
    case GCU_V0_1_ORDER_RANGING:
        return 1;
    case GCU_V0_1_ORDER_PALETTE:
    case GCU_V0_1_ORDER_NIGHT_VISION:
        return 2;
    case GCU_V0_1_ORDER_ZOOM_TO:
        return 3;
    case GCU_V0_1_ORDER_CLICK_TO_AIM:
        return 5;
    case GCU_V0_1_ORDER_TRACK:
        return 10;
    case GCU_V0_1_ORDER_GAZE_GUIDE:
        return 12;
    default:
        return raw_size(&cmd->params.raw);
    }
}

const char *gcu_v0_1_command_name(uint8_t order)
{
    const command_row *row = find_v0_1_command(order);
    return row == NULL ? NULL : row->name;
}

const char *gcu_v0_1_state_name(uint8_t order, uint8_t state)
{
    return state_name_of(find_v0_1_command(order), find_v0_1_state(order, state));
}

uint8_t gcu_v0_1_failed_cameras(uint8_t order, uint8_t state)
{
    return failed_cameras_of(find_v0_1_command(order), find_v0_1_state(order, state), state);
}

/* ---- Packets ------------------------------------------------------------ */

void gcu_v0_1_host_packet_init(gcu_v0_1_host_packet *pkt)
{
    if (pkt != NULL) {
        memset(pkt, 0, sizeof *pkt);
        pkt->version = GCU_V0_1_VERSION;
    }
}

int gcu_v0_1_encode_host(const gcu_v0_1_host_packet *pkt, uint8_t *buf, size_t size)
{
    int n;
    size_t length;
    int rc;
    if (pkt == NULL || buf == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    n = v0_1_command_size(&pkt->command);
    if (n < 0) {
        return n;
    }
    if (pkt->version != GCU_V0_1_VERSION) {
        return GCU_ERR_INVALID_VALUE;
    }
    length = (size_t)GCU_MIN_LENGTH + (size_t)n;
    if (size < length) {
        return GCU_ERR_BUFFER_TOO_SMALL;
    }
    rc = encode_v0_1_params(&pkt->command, buf + GCU_PAYLOAD_OFFSET);
    if (rc != GCU_OK) {
        return rc;
    }
    if (!pack_host_main(&pkt->main, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    if (!pkt->has_sub) {
        memset(buf + GCU_SUB_OFFSET, 0, GCU_SUB_SIZE);
    } else if (!pack_host_sub(&pkt->sub, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    finish(buf, GCU_HOST_HEADER_0, GCU_HOST_HEADER_1, length, pkt->version, pkt->command.order);
    return (int)length;
}

/* The fields of a framed host packet of V0.1 (gcu_check_frame passed). */
static int decode_v0_1_host_body(const uint8_t *data, size_t len, gcu_v0_1_host_packet *out)
{
    out->version = data[GCU_VERSION_OFFSET];
    unpack_host_main(data, &out->main);
    out->has_sub = any_nonzero(data + GCU_SUB_OFFSET, GCU_SUB_SIZE);
    if (out->has_sub) {
        unpack_host_sub(data, &out->sub);
    } else {
        memset(&out->sub, 0, sizeof out->sub);
    }
    return decode_v0_1_params(data[GCU_ORDER_OFFSET], data + GCU_PAYLOAD_OFFSET, len - GCU_MIN_LENGTH, &out->command);
}

int gcu_v0_1_decode_host(const uint8_t *data, size_t len, gcu_v0_1_host_packet *out)
{
    int rc;
    if (out == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    rc = gcu_check_frame(data, len);
    if (rc != GCU_OK) {
        return rc;
    }
    if (data[0] != GCU_HOST_HEADER_0) {
        return GCU_ERR_BAD_HEADER;
    }
    if (data[GCU_VERSION_OFFSET] != GCU_V0_1_VERSION) {
        return GCU_ERR_UNSUPPORTED_VERSION;
    }
    return decode_v0_1_host_body(data, len, out);
}

void gcu_v0_1_gcu_packet_init(gcu_v0_1_gcu_packet *pkt)
{
    if (pkt != NULL) {
        memset(pkt, 0, sizeof *pkt);
        pkt->version = GCU_V0_1_VERSION;
    }
}

int gcu_v0_1_encode_gcu(const gcu_v0_1_gcu_packet *pkt, uint8_t *buf, size_t size)
{
    int n;
    size_t length;
    if (pkt == NULL || buf == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    n = feedback_size(find_v0_1_command(pkt->feedback.order), &pkt->feedback);
    if (n < 0) {
        return n;
    }
    if (pkt->version != GCU_V0_1_VERSION) {
        return GCU_ERR_INVALID_VALUE;
    }
    length = (size_t)GCU_MIN_LENGTH + (size_t)n;
    if (size < length) {
        return GCU_ERR_BUFFER_TOO_SMALL;
    }
    encode_feedback(&pkt->feedback, buf + GCU_PAYLOAD_OFFSET);
    if (!pack_v0_1_gcu_main(&pkt->main, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    if (!pkt->has_sub) {
        memset(buf + GCU_SUB_OFFSET, 0, GCU_SUB_SIZE);
    } else if (!pack_v0_1_gcu_sub(&pkt->sub, buf)) {
        return GCU_ERR_INVALID_VALUE;
    }
    finish(buf, GCU_GCU_HEADER_0, GCU_GCU_HEADER_1, length, pkt->version, pkt->feedback.order);
    return (int)length;
}

/* The fields of a framed gcu packet of V0.1 (gcu_check_frame passed). */
static int decode_v0_1_gcu_body(const uint8_t *data, size_t len, gcu_v0_1_gcu_packet *out)
{
    out->version = data[GCU_VERSION_OFFSET];
    unpack_v0_1_gcu_main(data, &out->main);
    out->has_sub = any_nonzero(data + GCU_SUB_OFFSET, GCU_SUB_SIZE);
    if (out->has_sub) {
        unpack_v0_1_gcu_sub(data, &out->sub);
    } else {
        memset(&out->sub, 0, sizeof out->sub);
    }
    return decode_feedback(find_v0_1_command(data[GCU_ORDER_OFFSET]), data[GCU_ORDER_OFFSET], data + GCU_PAYLOAD_OFFSET, len - GCU_MIN_LENGTH, &out->feedback);
}

int gcu_v0_1_decode_gcu(const uint8_t *data, size_t len, gcu_v0_1_gcu_packet *out)
{
    int rc;
    if (out == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    rc = gcu_check_frame(data, len);
    if (rc != GCU_OK) {
        return rc;
    }
    if (data[0] != GCU_GCU_HEADER_0) {
        return GCU_ERR_BAD_HEADER;
    }
    if (data[GCU_VERSION_OFFSET] != GCU_V0_1_VERSION) {
        return GCU_ERR_UNSUPPORTED_VERSION;
    }
    return decode_v0_1_gcu_body(data, len, out);
}

/* ---- Pod models and supported commands ---------------------------------- */

const char *gcu_v0_1_model_name(uint8_t pod_code)
{
    return gcu_model_name(pod_code); /* the same pod codes as V0.2 */
}

bool gcu_v0_1_supports(uint8_t pod_code, uint8_t order)
{
    (void)pod_code; /* no supported-command list: every model supports every order defined */
    return find_v0_1_command(order) != NULL;
}
#endif /* GCU_NO_V0_1 */

/* ==== Every protocol version ============================================= */

static bool version_ok(uint8_t version)
{
    switch (version) {
    case GCU_VERSION:
#ifndef GCU_NO_V0_1
    case GCU_V0_1_VERSION:
#endif
        return true;
    default:
        return false;
    }
}

/* The framing checks (gcu_internal.h), then a version byte built in. */
int gcu_check_frame(const uint8_t *data, size_t len)
{
    int rc = check_framing(data, len);
    if (rc == GCU_OK && !version_ok(data[GCU_VERSION_OFFSET])) {
        return GCU_ERR_UNSUPPORTED_VERSION;
    }
    return rc;
}

/* ---- Stream parser (gcu_stream.c) --------------------------------------- */

/* gcu_internal.h: the longest packet of `order` in protocol `version`, for the stream parser. */
size_t gcu_internal_longest_packet(uint8_t version, bool host, uint8_t order)
{
    const command_row *row;
    switch (version) {
    case GCU_VERSION: /* V0.2 */
        row = find_command(order);
        break;
#ifndef GCU_NO_V0_1
    case GCU_V0_1_VERSION: /* V0.1 */
        row = find_v0_1_command(order);
        break;
#endif
    default:
        return GCU_MAX_LENGTH;
    }
    if (row == NULL) {
        return GCU_MAX_LENGTH;
    }
    return (size_t)GCU_MIN_LENGTH + (host ? (size_t)row->param_size : (row->flags & HAS_STATE) != 0u ? 1u : 0u);
}

int gcu_encode(const gcu_packet *pkt, uint8_t *buf, size_t size)
{
    if (pkt == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    /* the version byte is the first member of every packet struct of a direction */
    switch (pkt->direction) {
    case GCU_DIRECTION_HOST:
#ifndef GCU_NO_V0_1
        if (pkt->u.host.version == GCU_V0_1_VERSION) {
            return gcu_v0_1_encode_host(&pkt->u.v0_1_host, buf, size);
        }
#endif
        return gcu_encode_host(&pkt->u.host, buf, size);
    case GCU_DIRECTION_GCU:
#ifndef GCU_NO_V0_1
        if (pkt->u.gcu.version == GCU_V0_1_VERSION) {
            return gcu_v0_1_encode_gcu(&pkt->u.v0_1_gcu, buf, size);
        }
#endif
        return gcu_encode_gcu(&pkt->u.gcu, buf, size);
    default:
        return GCU_ERR_INVALID_VALUE;
    }
}

int gcu_decode(const uint8_t *data, size_t len, gcu_packet *out)
{
    int rc;
    if (out == NULL) {
        return GCU_ERR_INVALID_VALUE;
    }
    rc = gcu_check_frame(data, len);
    if (rc != GCU_OK) {
        return rc;
    }
    switch (data[GCU_VERSION_OFFSET]) {
#ifndef GCU_NO_V0_1
    case GCU_V0_1_VERSION:
        if (data[0] == GCU_HOST_HEADER_0) {
            out->direction = GCU_DIRECTION_HOST;
            return decode_v0_1_host_body(data, len, &out->u.v0_1_host);
        }
        out->direction = GCU_DIRECTION_GCU;
        return decode_v0_1_gcu_body(data, len, &out->u.v0_1_gcu);
#endif
    default: /* GCU_VERSION: gcu_check_frame lets no other version through */
        if (data[0] == GCU_HOST_HEADER_0) {
            out->direction = GCU_DIRECTION_HOST;
            return decode_host_body(data, len, &out->u.host);
        }
        out->direction = GCU_DIRECTION_GCU;
        return decode_gcu_body(data, len, &out->u.gcu);
    }
}

