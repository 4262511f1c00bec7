<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS 2.9 default profile for MPCG_DDS_NETWORK=default
     (FASTRTPS_DEFAULT_PROFILES_FILE). UDPv4 on 127.0.0.1 only and NO built-in
     transports, so no shared memory: containers on the host network but in
     separate IPC namespaces look like one host to Fast DDS, which would then
     pick shared memory, discover each other and deliver no data. Discovery
     is unicast to the first 32 participants' ports on 127.0.0.1. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp_loopback</transport_id>
      <type>UDPv4</type>
      <interfaceWhiteList>
        <address>127.0.0.1</address>
      </interfaceWhiteList>
      <maxInitialPeersRange>32</maxInitialPeersRange>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="mpcg_udp_loopback" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>udp_loopback</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
      <builtin>
        <initialPeersList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </initialPeersList>
      </builtin>
    </rtps>
  </participant>
</profiles>
