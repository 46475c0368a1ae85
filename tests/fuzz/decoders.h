// SPDX-License-Identifier: GPL-2.0-or-later
// One fuzz function per decoder (defined in decoders.cpp). Each feeds arbitrary bytes to the
// decoder (which must never crash, hang or trip a sanitizer) and, when it accepts them, checks
// the round trip decode -> encode -> decode gives the same value (else it traps, which libFuzzer
// reports). fuzz_main.cpp calls the one named by AE_FUZZ_FN.
#pragma once

#include "tests/fuzz/fuzz_input.h"

namespace ae::fuzz {

void blink1_command(Input in);
void blink1_colour_reply(Input in);
void blink1_version_reply(Input in);
void blinkstick_command(Input in);
void blinkstick_replies(Input in);
void luxafor_command(Input in);
void kuando_report(Input in);
void embrava_command(Input in);
void delcom_command(Input in);
void delcom_firmware_info(Input in);
void udmx_request(Input in);
void dmx_fixture_slots(Input in);
void edutainer_lamp_set_levels(Input in);
void edutainer_lamp_watchdog(Input in);
void edutainer_lamp_status(Input in);
void edutainer_lamp_modbus_set_levels(Input in);
void edutainer_lamp_modbus_watchdog(Input in);
void edutainer_lamp_modbus_status(Input in);
void modbus_decode_colour(Input in);


}  // namespace ae::fuzz
