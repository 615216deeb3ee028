<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS 0.10 configuration that mirrors what transport generates programmatically for a
  default TransportConfig (transport/cyclone/config_xml.cc; the FLAM processes do NOT read this
  file). It is for Cyclone tools that join a run or measure the network the way the processes use
  it, e.g.
    CYCLONEDDS_URI=file://$PWD/deploy/profiles/cyclonedds.xml ddsperf -D 10 sub
  tests/system/profiles_test.cc checks that it stays equal to the code.

  Defaults as in a run file without a transport section: interface lo, no multicast, unicast
  discovery with peer 127.0.0.1 (64 participant indices per host), participant lease 6 s announced
  every 2 s, 64 KB datagrams, 63 KiB fragments, 4 MiB socket buffers, 64 MiB unacknowledged data
  per writer. The processes cap the socket buffers' minimum at net.core.rmem_max / wmem_max (Cyclone
  refuses to start below its minimum); lower min below if your kernel's limits are smaller.
  QoS (reliability, history, durability, partition = run name) is not part of a Cyclone
  configuration: the topics' QoS are in transport/topics.cc (and in fastdds.xml beside this).
  Multi-host runs: set NetworkInterface to the NIC and list every host under Peers (or enable
  AllowMulticast), as transport.interface/peers/multicast do.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
      <FragmentSize>63KiB</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>63</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>6000ms</LeaseDuration>
      <SPDPInterval>2000ms</SPDPInterval>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="4194304B" max="4194304B"/>
      <SocketSendBufferSize min="4194304B" max="4194304B"/>
      <Watermarks>
        <WhcHigh>64MiB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
