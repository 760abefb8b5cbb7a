<?xml version="1.0" encoding="UTF-8"?>
<!-- roadrig QoS, lab profile: processes on several machines. UDPv4 unicast to a peer list (no
     multicast needed). The rig's addresses are best given with the peers option of every role and
     of launch (peers ADDR,ADDR: it replaces this file's transports and peers); or edit the
     initialPeersList below. Plain RTPS over UDP, readable by other DDS implementations. Loaded
     explicitly by file. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>roadrig_udp</transport_id>
        <type>UDPv4</type>
        <!-- A peer address without a port is announced to participant ids below this only; the
             processes take ids 0-59 (the default, 4, discovered nothing: docs/fast-dds.md). -->
        <maxInitialPeersRange>60</maxInitialPeersRange>
        <!-- The kernel caps it at net.core.rmem_max (the socket gets twice that); the default
             buffer overflowed at the monitor across hosts (docs/performance.md). -->
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="roadrig_participant">
      <rtps>
        <userTransports>
          <transport_id>roadrig_udp</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <!-- The rig's machines (loopback here so that the file works as shipped). -->
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <discovery_config>
            <!-- A vanished participant (its process or host gone) is dropped after 0.6 s instead
                 of the default 20 s: in lockstep that is what confirms a lost peer
                 (runtime/node_common.h, kParticipantLease), named within 1 s. -->
            <leaseDuration><nanosec>600000000</nanosec></leaseDuration>
            <leaseAnnouncement><nanosec>150000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Lockstep data (road, driver, state): reliable, every sample kept within bounded limits so
         that a full reader blocks the writer (back-pressure), fast heartbeats so that one lost
         packet costs milliseconds, not seconds; writer liveliness with a 200 ms lease. -->
    <data_writer profile_name="roadrig_lockstep_writer">
      <qos>
        <!-- Data sharing off: Fast DDS enables it by default for unkeyed types on one host, and
             its listener thread was seen spinning at 100 % CPU after its peer left. Shared
             memory transport stays on (faster here for small samples, docs/fast-dds.md). -->
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <!-- short: the callers retry, checking their peers' liveliness in between -->
          <max_blocking_time><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <!-- Manual by topic, asserted by each process's keeper thread every 50 ms
             (runtime/transport.h). AUTOMATIC was measured not to work here: any live participant's
             automatic assertion kept a SIGKILLed peer's writer alive until the participant lease
             (2 s); MANUAL_BY_TOPIC on both ends reported the death after 180-200 ms. -->
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>200000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>1024</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="roadrig_lockstep_reader">
      <qos>
        <!-- Data sharing off: Fast DDS enables it by default for unkeyed types on one host, and
             its listener thread was seen spinning at 100 % CPU after its peer left. Shared
             memory transport stays on (faster here for small samples, docs/fast-dds.md). -->
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <!-- must be MANUAL_BY_TOPIC here too, see the writer -->
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>200000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>1024</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <!-- The driver topic: the lockstep profiles with exclusive ownership. -->
    <data_writer profile_name="roadrig_driver_writer">
      <qos>
        <!-- Exclusive ownership: of several driver processes only the strongest alive one
             steers; each sets its strength (the strength option of roadrig driver). -->
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <!-- Data sharing off: Fast DDS enables it by default for unkeyed types on one host, and
             its listener thread was seen spinning at 100 % CPU after its peer left. Shared
             memory transport stays on (faster here for small samples, docs/fast-dds.md). -->
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability>
          <kind>RELIABLE</kind>
          <!-- short: the callers retry, checking their peers' liveliness in between -->
          <max_blocking_time><nanosec>100000000</nanosec></max_blocking_time>
        </reliability>
        <!-- Manual by topic, asserted by each process's keeper thread every 50 ms
             (runtime/transport.h). AUTOMATIC was measured not to work here: any live participant's
             automatic assertion kept a SIGKILLed peer's writer alive until the participant lease
             (2 s); MANUAL_BY_TOPIC on both ends reported the death after 180-200 ms. -->
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>200000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>1024</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <times>
        <heartbeatPeriod><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="roadrig_driver_reader">
      <qos>
        <!-- Exclusive ownership: of several driver processes only the strongest alive one
             steers; each sets its strength (the strength option of roadrig driver). -->
        <ownership><kind>EXCLUSIVE</kind></ownership>
        <!-- Data sharing off: Fast DDS enables it by default for unkeyed types on one host, and
             its listener thread was seen spinning at 100 % CPU after its peer left. Shared
             memory transport stays on (faster here for small samples, docs/fast-dds.md). -->
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <!-- must be MANUAL_BY_TOPIC here too, see the writer -->
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>200000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>1024</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>1024</max_samples_per_instance>
          <allocated_samples>1024</allocated_samples>
        </resourceLimitsQos>
      </topic>
    </data_reader>

    <!-- The plant's progress (the pacing of open-loop producers): only the newest counts, late
         joiners get it; liveliness as the lockstep topics, so a vanished plant is noticed. -->
    <data_writer profile_name="roadrig_progress_writer">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>200000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <times>
        <heartbeatPeriod><nanosec>10000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="roadrig_progress_reader">
      <qos>
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration><nanosec>200000000</nanosec></lease_duration>
        </liveliness>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
    </data_reader>

    <!-- Run control and metrics: late joiners get the last value. -->
    <data_writer profile_name="roadrig_control_writer">
      <qos>
        <!-- Data sharing off: Fast DDS enables it by default for unkeyed types on one host, and
             its listener thread was seen spinning at 100 % CPU after its peer left. Shared
             memory transport stays on (faster here for small samples, docs/fast-dds.md). -->
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <!-- Fast heartbeats: a last word (the plant's end) lost on a flooded UDP socket is repaired
           within the sender's short flush before exit; with the default 3 s it was not, and a
           monitor under load waited for an end that never came. -->
      <times>
        <heartbeatPeriod><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="roadrig_control_reader">
      <qos>
        <!-- Data sharing off: Fast DDS enables it by default for unkeyed types on one host, and
             its listener thread was seen spinning at 100 % CPU after its peer left. Shared
             memory transport stays on (faster here for small samples, docs/fast-dds.md). -->
        <data_sharing><kind>OFF</kind></data_sharing>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <topic>
        <!-- one reader hears every process: room for the last value of each -->
        <historyQos><kind>KEEP_LAST</kind><depth>32</depth></historyQos>
      </topic>
    </data_reader>
  </profiles>
</dds>
