<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPDX-License-Identifier: MIT
     fdisim on this host (the default; the code's built-in QoS mirrors it): shared memory, with
     UDP bound to 127.0.0.1 as fallback. Nothing leaves the host.
     Use: FASTRTPS_DEFAULT_PROFILES_FILE=deploy/dds/localhost.xml fdisim launch S.yaml --transport profile -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>fdisim_shm</transport_id>
        <type>SHM</type>
        <segment_size>2097152</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>fdisim_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="fdisim_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>fdisim_shm</transport_id>
          <transport_id>fdisim_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>4</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
