<?xml version="1.0" encoding="UTF-8"?>
<root BTCPP_format="4" main_tree_to_execute="MainTree">
    <BehaviorTree ID="MainTree">
        <ReactiveSequence>
            <ReactiveFallback>
                <On object="tape" place="drawer"/>
                <ReactiveSequence>
                    <ReactiveFallback>
                        <Holding object="tape"/>
                        <ReactiveSequence>
                            <HandEmpty/>
                            <Open target="tape"/>
                            <Reachable object="tape"/>
                            <Pick object="tape"/>
                        </ReactiveSequence>
                    </ReactiveFallback>
                    <Open target="drawer_spot_2"/>
                    <Clear place="drawer_spot_2"/>
                    <MakeRoomIn object="tape" area="drawer" place="drawer_spot_2"/>
                </ReactiveSequence>
            </ReactiveFallback>
        </ReactiveSequence>
    </BehaviorTree>
    <TreeNodesModel>
        <Condition ID="Clear">
            <input_port name="place"/>
        </Condition>
        <Condition ID="HandEmpty"/>
        <Condition ID="Holding">
            <input_port name="object"/>
        </Condition>
        <Action ID="MakeRoomIn">
            <input_port name="object"/>
            <input_port name="area"/>
            <input_port name="place"/>
        </Action>
        <Condition ID="On">
            <input_port name="object"/>
            <input_port name="place"/>
        </Condition>
        <Condition ID="Open">
            <input_port name="target"/>
        </Condition>
        <Action ID="Pick">
            <input_port name="object"/>
        </Action>
        <Condition ID="Reachable">
            <input_port name="object"/>
        </Condition>
    </TreeNodesModel>
</root>
