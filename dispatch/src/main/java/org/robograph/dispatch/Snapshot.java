package org.robograph.dispatch;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.robograph.dispatch.engine.InstanceState;
import org.robograph.dispatch.engine.TaskInfo;

/**
 * What a late monitor needs before following {@code Petri_Net_Status}: nets loaded (content hash → name),
 * instances with marking and variables, and the serial slot; {@code seq} is the last status number.
 */
public record Snapshot(String dispatcher, long seq, double time, Map<String, String> nets,
                       List<InstanceView> instances, Optional<String> serialRunning, List<String> suspended,
                       List<String> queued) {

    public record InstanceView(String id, String net, String netHash, InstanceState state, List<String> marking,
                               Map<String, Object> vars, Map<String, Object> params, TaskInfo task,
                               Map<String, Double> timers) {
    }

    public Map<String, Object> toData() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("dispatcher", dispatcher);
        m.put("seq", seq);
        m.put("time", time);
        m.put("nets", nets);
        List<Map<String, Object>> is = new ArrayList<>();
        for (InstanceView v : instances) {
            Map<String, Object> i = new LinkedHashMap<>();
            i.put("id", v.id());
            i.put("net", v.net());
            i.put("hash", v.netHash());
            i.put("state", v.state().name().toLowerCase(java.util.Locale.ROOT));
            i.put("marking", v.marking());
            i.put("vars", v.vars());
            i.put("params", v.params());
            i.put("owner", v.task().owner());
            i.put("priority", v.task().priority());
            i.put("mode", v.task().mode().xmlName());
            i.put("parent", v.task().parent().orElse(null));
            i.put("timers", v.timers());
            is.add(i);
        }
        m.put("instances", is);
        m.put("serial", serialRunning.orElse(null));
        m.put("suspended", suspended);
        m.put("queued", queued);
        return m;
    }
}
