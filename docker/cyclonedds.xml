<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS 0.10 configuration for MPCG_DDS_NETWORK=default (CYCLONEDDS_URI):
     the same as the built-in loopback set-up. Unicast discovery on 127.0.0.1,
     for containers on the host network (network_mode: host). Without
     multicast, ParticipantIndex must be auto and the peers listed.
     Shared memory (iceoryx) stays off (the default). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>31</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <!-- Receive buffers as in the built-in set-up (services/dds/src/vendor.cpp
         says why): 256 KiB, chunks of 128 KiB. -->
    <Sizing>
      <ReceiveBufferSize>256KiB</ReceiveBufferSize>
      <ReceiveBufferChunkSize>128KiB</ReceiveBufferChunkSize>
    </Sizing>
  </Domain>
</CycloneDDS>
