"""natnet_dump on the shared Motive capture (518 frames; its README gives the
first frame's latency, (transmit - mid-exposure) / clock = 5.495 ms):
--frames-only hides the other packets but still learns the version and the
clock from them, with or without --version."""
import os
import subprocess

import pytest
import roslib.packages

REPO = os.path.realpath(os.path.join(os.path.dirname(__file__), "..", ".."))
CAPTURE = os.path.join(REPO, "test", "data", "natnet-3.0-motive-2.1", "traffic.pcapng")


def dump(*args):
    tool = roslib.packages.find_node("prismbot", "natnet_dump")
    assert tool, "natnet_dump is not built"
    return subprocess.run([tool[0]] + list(args) + [CAPTURE], check=True, stdout=subprocess.PIPE,
                          universal_newlines=True).stdout.splitlines()


@pytest.mark.parametrize("version", [[], ["--version", "3.0"]], ids=["from SERVERINFO", "given"])
def test_frames_only_decodes_every_frame_with_its_latency(version):
    lines = dump("--frames-only", *version)
    packets = [l for l in lines if not l.startswith(" ")]
    frames = [l for l in lines if l.startswith("  frame ")]
    assert len(packets) == 518 and all("FRAMEOFDATA" in l for l in packets), packets[:3]
    assert len(frames) == 518
    assert all(", latency " in l for l in frames), [l for l in frames if "latency" not in l][:3]
    assert ", latency 5.495 ms" in frames[0]
    assert not any("give --version" in l for l in lines)


def test_without_the_flag_the_other_packets_are_shown():
    lines = dump()
    assert any("SERVERINFO" in l for l in lines)
    assert sum(1 for l in lines if "FRAMEOFDATA" in l) == 518
