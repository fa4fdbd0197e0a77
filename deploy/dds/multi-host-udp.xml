<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPDX-License-Identifier: MIT
     Prefer `--transport lab --address THIS_HOST` (or FDISIM_ADDRESS): the same settings without
     editing XML (docs/DEPLOYMENT.md). This file is for settings the options do not cover.
     fdisim over several hosts on one lab network: UDPv4 with multicast discovery, bound to the
     lab interface and loopback. Replace LAB_ADDRESS below with THIS host's address on the lab
     network (one file per host), then on every host:
       FASTRTPS_DEFAULT_PROFILES_FILE=multi-host-udp.xml fdisim component NAME S.yaml \
         --domain D --token T --transport profile
     and on one host the coordinator (fdisim coordinator S.yaml --domain D --token T
     --transport profile). As shipped (LAB_ADDRESS left in) it stays on loopback, so trying it
     leaks nothing. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>fdisim_udp_lab</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <!-- <address>LAB_ADDRESS</address> -->
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="fdisim_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>fdisim_udp_lab</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>6</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
