// Imports the packed package as a user project would (make typescript-pack installs the tarball
// into an empty project and runs this there): an encode/decode round trip and the CRC check.
import { CRC16_CHECK, crc16, decode, encode, hostPacket } from "xfgcu";

const packet = hostPacket({ command: { command: "zoom_to", cameras: 0x01, zoom: 5000 } });
const back = decode(encode(packet));
if (back.direction !== "host" || back.command.command !== "zoom_to" || back.command.zoom !== 5000) {
  throw new Error("round trip through the installed package failed");
}
if (crc16(new TextEncoder().encode("123456789")) !== CRC16_CHECK) {
  throw new Error("CRC check value");
}
console.log(`npm package ok: ${process.argv[2] ?? ""} installs and imports`);
