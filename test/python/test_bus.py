"""assignment1.bus on plain data: getBusInfo's answer read, and rospy's transport still
recording a message's sender where bus.sender_of reads it (a private member: this test is there
to fail when rospy changes it)."""
import io
import socket
import struct
import unittest

from rospy.impl.tcpros_base import TCPROSTransport, TCPROSTransportProtocol
from std_msgs.msg import String

from assignment1 import bus


class BusInfoTest(unittest.TestCase):
    def test_outbound_topics_to_a_node_on_live_connections(self):
        info = [[1, "/client", "o", "TCPROS", "/info/feedback", True, "..."],
                [2, "/client", "o", "TCPROS", "/info/result", False, "..."],  # not connected yet
                [3, "/other", "o", "TCPROS", "/info/status", True, "..."],
                [4, "/client", "i", "TCPROS", "/info/goal", True, "..."],
                [5, "/client", "o", "TCPROS", "/info/status"]]  # an older node: no "connected" field
        self.assertEqual(bus.outbound_topics(info, "/client"), {"/info/feedback", "/info/status"})


class SenderOfTest(unittest.TestCase):
    def test_a_message_received_through_rospys_transport_names_its_sender(self):
        ours, theirs = socket.socketpair()
        self.addCleanup(ours.close)
        self.addCleanup(theirs.close)
        transport = TCPROSTransport(TCPROSTransportProtocol("/chatter", String), "/chatter",
                                    header={"callerid": "/talker", "topic": "/chatter"})
        transport.set_socket(ours, "/talker")
        data = io.BytesIO()
        String(data="hello").serialize(data)
        theirs.sendall(struct.pack("<I", len(data.getvalue())) + data.getvalue())
        msgs = transport.receive_once()
        self.assertEqual([m.data for m in msgs], ["hello"])
        self.assertEqual(bus.sender_of(msgs[0]), "/talker")

    def test_a_message_not_received_says_so(self):
        with self.assertRaises(RuntimeError):
            bus.sender_of(String(data="made here"))


if __name__ == "__main__":
    unittest.main()
