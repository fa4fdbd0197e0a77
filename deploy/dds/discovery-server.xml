<?xml version="1.0" encoding="UTF-8" ?>
<!-- SPDX-License-Identifier: MIT
     Prefer `--transport lab --address THIS_HOST --discovery-server SERVER:11811` (or
     FDISIM_ADDRESS, FDISIM_DISCOVERY_SERVER): the same without editing XML (docs/DEPLOYMENT.md).
     Keep 127.0.0.1 in the whitelist: Fast DDS hands members on the server's own host out as
     127.0.0.1, and without a loopback socket they never match (measured, issue 25).
     fdisim over several hosts with a discovery server instead of multicast (networks that
     drop multicast). Start the server on one host (fastdds-tools):
       fastdds discovery -i 0 -l SERVER_ADDRESS -p 11811
     then every process is a client of it:
       FASTRTPS_DEFAULT_PROFILES_FILE=discovery-server.xml fdisim component NAME S.yaml \
         --domain D --token T --transport profile
     Replace 127.0.0.1 in the server's locator with SERVER_ADDRESS, and add this host's
     address to the whitelist (beside 127.0.0.1).
     The prefix is the one `fastdds discovery -i 0` uses. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>fdisim_udp_lab</transport_id>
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
          <transport_id>fdisim_udp_lab</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>127.0.0.1</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration><sec>6</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
