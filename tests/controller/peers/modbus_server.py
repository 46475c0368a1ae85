#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-or-later
# A Modbus server for the controller's interop tests, on Debian's python3-pymodbus (3.0.0).
# 100 holding and 100 input registers at 0..99 (higher addresses answer "illegal data address").
#   modbus_server.py tcp PORT [UNIT]      modbus_server.py rtu DEVICE [UNIT]
import logging
import sys

from pymodbus.datastore import ModbusSequentialDataBlock, ModbusServerContext, ModbusSlaveContext

logging.basicConfig(level=logging.CRITICAL)


def main() -> int:
    mode, where = sys.argv[1], sys.argv[2]
    unit = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    store = ModbusSlaveContext(
        hr=ModbusSequentialDataBlock(0, [0] * 100),
        ir=ModbusSequentialDataBlock(0, list(range(100))),
        zero_mode=True,
    )
    context = ModbusServerContext(slaves={unit: store}, single=False)
    print("ready", flush=True)
    if mode == "tcp":
        from pymodbus.server import StartTcpServer
        StartTcpServer(context=context, address=("127.0.0.1", int(where)))
    else:
        from pymodbus.server import StartSerialServer
        from pymodbus.transaction import ModbusRtuFramer
        StartSerialServer(context=context, framer=ModbusRtuFramer, port=where, baudrate=19200,
                          bytesize=8, parity="N", stopbits=1, timeout=0.05)
    return 0


if __name__ == "__main__":
    sys.exit(main())
