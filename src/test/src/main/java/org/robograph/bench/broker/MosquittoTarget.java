package org.robograph.bench.broker;

import com.hivemq.client.mqtt.MqttClient;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.mqtt3.Mqtt3AsyncClient;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/** Debian's Mosquitto on a free loopback port, driven by the HiveMQ MQTT client (MQTT 3.1.1, QoS 0). */
final class MosquittoTarget implements BenchTarget {
    private Process process;
    private int port;

    @Override
    public String name() {
        return "mosquitto";
    }

    @Override
    public void start() throws Exception {
        Path bin = Processes.ensureInstalled("mosquitto", "mosquitto");
        port = Processes.freePort();
        Path conf = Files.createTempFile("mosquitto-bench", ".conf");
        Files.writeString(conf, "listener " + port + " 127.0.0.1\nallow_anonymous true\n"
                + "max_queued_messages 0\nmax_queued_bytes 0\npersistence false\n");
        process = Processes.start(List.of(bin.toString(), "-c", conf.toString()),
                Files.createTempFile("mosquitto-bench", ".log"));
        Processes.awaitPort(port, process, 10_000);
    }

    @Override
    public Conn connect(String id) throws Exception {
        Mqtt3AsyncClient c = MqttClient.builder().useMqttVersion3().identifier("bench-" + id)
                .serverHost("127.0.0.1").serverPort(port).buildAsync();
        c.connect().get(10, TimeUnit.SECONDS);
        return new Conn() {
            @Override
            public void subscribe(String subject, Consumer<byte[]> handler) throws Exception {
                c.subscribeWith().topicFilter(subject).qos(MqttQos.AT_MOST_ONCE)
                        .callback(p -> handler.accept(p.getPayloadAsBytes())).send().get(10, TimeUnit.SECONDS);
            }

            @Override
            public void publish(String subject, byte[] payload) {
                c.publishWith().topic(subject).qos(MqttQos.AT_MOST_ONCE).payload(payload).send();
            }

            @Override
            public void sync() {
                // the SUBACK awaited in subscribe() already confirms the subscription
            }

            @Override
            public void close() throws Exception {
                c.disconnect().get(10, TimeUnit.SECONDS);
            }
        };
    }

    @Override
    public void close() throws Exception {
        Processes.stop(process);
    }
}
