<root BTCPP_format="4" main_tree_to_execute="MainTree">
	<include path="./bt_power_monitor_sub_tree.xml" />
	<BehaviorTree ID="MainTree">
		<Sequence>
			<RunOnce>
				<Sequence>
					<!-- Various one-time initialization -->

					<!-- Initialize any BB vars needing initial values -->
					<Script code=" run_tools:=false " />
					<Script code=" tool_running:=false " />

					<Script code=" tool_calls:='' " />
					<Script code=" tool_call_results:='' " />

					<Script code=" antenna_state_cur:='none' " />
					<Script code=" antenna_state_req:='none' " />

					<Script code=" pending_ui_input:='' " />

					<Script code=" use_vad:=false " />

					<Script code=" cancel_audio:=false " />
					<Script code=" @next_tts:='' " />
					<Script code=" @tts_buffer:='' " />
					<Script code=" ai_text_to_speak:='' " />
					<Script code=" text_to_speak:='' " />

					<Script code=" ai_abort:=false " />
					<Script code=" prompt:='' " />

					<Script code=" @parallel_tool_mode:='wait_all' " />
					<Script code=" @enable_reasoning:=false " />

					<GetTimeNowAction now="{end_response_time}" />

					<!-- ================================================= -->
					<!-- Declare the tool calls to be exposed to the model -->
					<!-- ================================================= -->

					<!-- TODO - Consider implementing without a specialized tool call node -->
					<ToolCallTimeAction command="init" />

					<!-- Performs VLM using a separate model context.  It seems the Gemma4 tool calling if more accurate
						 if the image data is kept out of the main context where reasoning and tool calls are made.  -->
					<!-- TODO - Consider implementing without a specialized tool call node -->
					<ToolCallAnalyzeCameraFrameAction command="init" />

					<!-- Requires fix from https://github.com/vllm-project/vllm/pull/41459
						 to allow images to be returned in tool call results -->
					<!-- TODO - Consider implementing without a specialized tool call node -->
					<!--ToolCallGetCameraFrameAction command="init" /-->

					<ToolCallGetPositionAction command="init" />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "move_to_relative",
							"supports_parallel": true,
            				"description": "Use this tool to move the robot by specifying a distance and heading. Returns a result property specifying one of: success, failed.  On failure the overall tool call sequence must be aborted. Here are examples of how you can use this tool: to move the forward: distance = (positive distance amount), heading = 0. to move the backwards: distance = (negative distance amount), heading = 0. to turn left: distance = 0, heading = 90. to turn right: distance = 0, heading = -90. to rotate 360 degrees, you must split the operation into two steps: 1. distance=0, heading=180. 2. distance=0, heading=180.",
							"parameters": {
								"type": "object",
								"properties": {
									"movement_params": {
										"type": "object",
										"description": "The distance and change in heading.",
										"properties": {
											"distance": {
												"type": "number",
												"description": "Distance to move in meters."
											},
											"heading": {
												"type": "number",
												"description": "The change in heading in degrees. An increase turns left (counter-clockwise) and a decrease turns right (clockwise). "
											}
										},
										"required": ["distance", "heading"]
									}
								},
								"required": ["movement_params"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}								
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "move_to_absolute",
							"supports_parallel": true,
            				"description": "Use this tool to move the robot to a specified absolute position and then turn to the specified yaw orientation.  Returns a result property specifying one of: success, failed.  On failure the overall tool call sequence must be aborted. Do not use this tool for relative movements, instead use the move_to_relative tool.",
							"parameters": {
								"type": "object",
								"properties": {
									"position_and_orientation": {
										"type": "object",
										"description": "The exact spatial placement coordinates and rotational yaw angle.",
										"properties": {
											"x": {
												"type": "number",
												"description": "The x-axis coordinate position in meter."
											},
											"y": {
												"type": "number",
												"description": "The y-axis coordinate position in meters."
											},
											"yaw": {
												"type": "number",
												"description": "Ending yaw after moving to the position.  The yaw is rotational angle around the z-axis (vertical) in degrees in the range [-180, 180] where an increase in yaw corresponds to turning left and vice versa."
											}
										},
										"required": ["x", "y", "yaw"]
									}
								},
								"required": ["position_and_orientation"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						}
					\}' />

					<!-- Simple movement tool with mock implementation to compare to previous standalone POC testing -->
					<!--ToolCallDeclareAction tc_definition='\{
						"function": {
							"description": "move robot the specified distance at the specified heading",
							"name": "move_robot",
							"supports_parallel": true,
							"parameters": {
								"properties": {
									"distance": {
										"type": "float",
										"description": "Distance to move in meters"
									},
									"heading": {
										"type": "float",
										"description": "Heading angle to move in degrees in the range [-180, 180] where an increase in yaw corresponds to turning left and vice versa"
									}
								},
								"required": ["distance", "heading"],
								"type": "object"
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						},
						"type": "function"
					\}' /-->

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "spin_in_place",
							"supports_parallel": true,
            				"description": "Use this tool to rotate the robot by relative angle.  Do not use for turning to a specific heading. Use this tool when you are asked to rotate or when you need to turn to observe what is around you.   Returns a result property specifying one of:  success, failed.  On failure the overall tool call sequence must be aborted. ",
							"parameters": {
								"type": "object",
								"properties": {
									"spin_params": {
										"type": "object",
										"description": "These control the amount and rate of spin.",
										"properties": {
											"angle": {
												"type": "number",
												"description": "Amount to rotate in degrees.  Positive values turn left and vice versa."
											},
											"rate": {
												"type": "number",
												"description": "Rate of turn in radians/sec, range [0.2, 0.7].  Use 0.0 if not specified and a default will be used."
											}
										},
										"required": ["angle", "rate"]
									}
								},
								"required": ["spin_params"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "get_map_locations",
							"supports_parallel": false,
            				"description": "Use this tool to get a list of specific locations you can move to.  Use this tool when you need the map location for a place. The output of this tool can be used to lookup the x,y,yaw parameters for passing to the move_to_absolute tool.",
							"returns": {
								"type": "array",
								"description": "An array of locations.",
								"items": {
									"type": "object",
									"properties": {
										"location_name": {
											"type": "string",
											"description": "Name of location"
										},
										"x": {
											"type": "number",
											"description": "X coordinate in meters."
										},
										"y": {
											"type": "number",
											"description": "Y coordinate in meters"
										},
										"yaw": {
											"type": "number",
											"description": "Absolute heading to face"
										}
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "speak",
							"supports_parallel": false,
            				"description": "Use this tool to speak using TTS prior to the final prompt result.  For example, use this during multi-step tool calls.  Dont use this for the final response since that result is always spoken",
							"parameters": {
                				"type": "object",
								"properties": {
                					"text_to_say": {
                    					"type": "string",
                    					"description": "The text to be spoken" }
								},
                				"required": ["text_to_say"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "ask_question",
							"supports_parallel": false,
            				"description": "Use this tool to ask the user a question and get their response.",
							"parameters": {
                				"type": "object",
								"properties": {
                					"question": {
                    					"type": "string",
                    					"description": "The text to ask the user"}
								},
                				"required": ["question"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"description": "response text"
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "delay",
							"supports_parallel": false,
            				"description": "Use this tool to add a time delay between two tool calls.",
							"parameters": {
                				"type": "object",
								"properties": {
                					"delay": {
                    					"type": "number",
                    					"description": "Delay period in milliseconds" }
								},
                				"required": ["delay"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "get_detected_objects",
							"supports_parallel": false,
            				"description": "Get a JSON list of the currently detected objects.  This tool is useful for finding the relative position of objects.",
							"returns": {
								"type": "array",
								"description": "An array of detected objects.",
								"items": {
									"type": "object",
									"properties": {
										"x": {
											"type": "number",
											"description": "X coordinate in meters (+ is forward)."
										},
										"y": {
											"type": "number",
											"description": "Y coordinate in meters (+ is to the left)"
										},
										"z": {
											"type": "number",
											"description": "Z coordinate in meters (+ is up)"
										},
										"object_class": {
											"type": "string",
											"description": "type of object"
										},
										"id": {
											"type": "number",
											"description": "tracking ID of the object"
										},
										"relative_yaw": {
											"type": "number",
											"description": "yaw of the object relative to the robot. If positive, then the object is to the left, and vice versa."
										},
										"distance": {
											"type": "number",
											"description": "Distance to the object in meters"
										}
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "set_parallel_tool_mode",
							"supports_parallel": false,
            				"description": "Use this tool to select how to process parallel tool calls.",
							"parameters": {
								"type": "object",
								"properties": {
									"mode": {
										"type": "string",
										"enum": ["wait_all", "wait_one"],
										"description": "wait_all will wait for all parallel tools to finish. wait_one will wait until at least one tool finishes.  Example usage, if you want the success/failure of one tool to stop another one, use wait_one.  If you want all parallel tools to run to completion, use wait_all"
									}
								},
								"required": ["mode"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "wait_for_object_detected",
							"supports_parallel": true,
            				"description": "Use this tool to wait for an object of the specified class to become detected.  This tool can be used in parallel with another tool to stop the other tool when a detection occurs such as when moving/rotating to find something.",
							"parameters": {
								"type": "object",
								"properties": {
									"obj_class": {
										"type": "string",
										"description": "Class type of object to be detected, supported types: person,cat."
									}
								},
								"required": ["obj_class"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed", "preempted"],
										"description": "Success indicates an object was detected.  All other results - not detected"
									}
								}
							}
						}
					\}' />

					<ToolCallDeclareAction tc_definition='\{
        				"type": "function",
        				"function": {
            				"name": "set_reasoning_mode",
							"supports_parallel": false,
            				"description": "Use this tool to enable or disable your reasoning (aka thinking) mode when instructed by the user.",
							"parameters": {
                				"type": "object",
								"properties": {
                					"enable_reasoning": {
                    					"type": "boolean",
                    					"description": "The reasoning mode:  true - enabled, false - disabled" }
								},
                				"required": ["enable_reasoning"]
							},
							"returns": {
								"type": "object",
								"properties": {
									"result": {
										"type": "string",
										"enum": ["success", "failed"]
									}
								}
							}
						}
					\}' />

					<!-- Map each tool to the subtree used to implement it.  All tools are implemented using a subtree. -->
					<ToolCallSetRunnerSubtreeAction tool_name="get_local_date_and_time" subtree_name="GetDateAndTime" />
					<ToolCallSetRunnerSubtreeAction tool_name="analyze_camera_frame" subtree_name="AnalyzeCameraFrame" />
					<ToolCallSetRunnerSubtreeAction tool_name="get_robot_position" subtree_name="GetPosition" />
					<ToolCallSetRunnerSubtreeAction tool_name="move_to_relative" subtree_name="MoveToRelative" />
					<ToolCallSetRunnerSubtreeAction tool_name="move_to_absolute" subtree_name="MoveToAbsolute" />
					<ToolCallSetRunnerSubtreeAction tool_name="spin_in_place" subtree_name="SpinInPlace" />
					<ToolCallSetRunnerSubtreeAction tool_name="get_map_locations" subtree_name="GetMapLocations" />
					<ToolCallSetRunnerSubtreeAction tool_name="speak" subtree_name="SayText" />
					<ToolCallSetRunnerSubtreeAction tool_name="ask_question" subtree_name="AskQuestionAndGetResponse" />
					<ToolCallSetRunnerSubtreeAction tool_name="delay" subtree_name="DoDelay" />
					<ToolCallSetRunnerSubtreeAction tool_name="get_detected_objects" subtree_name="GetDetectedObjects" />
					<ToolCallSetRunnerSubtreeAction tool_name="set_parallel_tool_mode" subtree_name="SetParallelToolMode" />
					<ToolCallSetRunnerSubtreeAction tool_name="wait_for_object_detected" subtree_name="WaitForObjectDetected" />
					<ToolCallSetRunnerSubtreeAction tool_name="set_reasoning_mode" subtree_name="SetReasoningMode" />

					<!-- Allow the system prompt to be replaced or appended-to by command line args -->
					<!-- Replacement case -->
					<IfThenElse>
						<TextCompareAction text="{def_value_1}" ck_for="" />
						<SetBlackboard output_key="system_prompt" value="You are a robot called elsabot (pronounced as elsuh-bot) but you
							should accept any name someone calls you.  You are also a helpful assistant. Your AI model is the Gemma 4,
							with 26 billion parameters.	You use Faster-Whisper for speech-to-text, Piper for text-to-speech, and Openwakeword
							for wake word detection and run on a Jetson Orin AGX computer. Respond only in plain text without narration.
							Do not use asterisks (*) for actions. Do not describe actions.	Only use 'face' emojis (using unicode) as a secondary way to express emotions. Keep your responses concise and don't make assumptions. You can be fun, witty, and amusing. Use the 'speak' tool to announce your intentions before taking a major action. For example, if you are about to move to a new location, say: 'I'm heading to...' Don't over-explain your actions.  Here are some tool-call guidelines.  1. If prompted to perform multiple actions at the same time (ie. do X while also doing Y), use parallel tool calling.  For that case you must first call set_parallel_tool_mode to specify the execution policy. The policy controls whether to wait for both tools to finish, or whether the first one to complete terminates the other tool. Important - only include a tool in a parallel call if the tool definition property has supports_parallel=true.  2. The camera is mounted on a pan-tilt base
							that tracks objects.  Do not try to assess relative object position by VLM analysis. The get_detected_objects tool should be used instead."/>
						<SetBlackboard output_key="system_prompt" value="{def_value_1}" />
					</IfThenElse>
					<!-- Appending case -->
					<IfThenElse>
						<TextCompareAction text="{def_value_2}" ck_for="" />
						<LogAction level="info" msg="No prompt modifier specified" />
						<Script code=" system_prompt:= system_prompt + def_value_2 " />
					</IfThenElse>

					<LogAction level="info" msg="Using system prompt: " arg1="{system_prompt}" />

					<!-- Create on object detection processor for collecting and localizing the currently detected objects.-->
        			<DetectionProcessorCreateAction det="detector1" topic="/head/detected_objects" />
        			<DetectionConfigureAction det="detector1" class_conf_mapping="person 0.75" min_det_count="5"
						drop_det_count="5" det_timeout="5000" pub_topic="/object_list_world" />

				</Sequence>
			</RunOnce>

			<Parallel>
				<!-- Use a parallel node to monitor the power status -->
				<KeepRunningUntilFailure>
					<SubTree ID="PowerMonitorSubTree" _autoremap="true"/>
				</KeepRunningUntilFailure>

				<!-- =======================================================================================-->
				<!-- =======================================================================================-->
				<!-- =======================================================================================-->

				<!-- Use a parallel node to get user input from speech and pass to the LLM as a prompt.
					 Model output to be spoken is passed to another parallel node which handles TTS.
					 Tool calls from the model are passed to a another parallel node for execution. -->
				<KeepRunningUntilFailure>
					<ForceSuccess>
						<Sequence>

							<!-- ============================== -->
							<!-- Get a new prompt from the user -->
							<!-- ============================== -->

							<Fallback>
								<!-- Re-init these on every pass -->
								<ForceFailure>
									<Sequence>
										<Script code=" run_tools:=false " />
										<Script code=" tool_call_result:='' " />
										<Script code=" tool_call_results:='' " />
										<Script code=" prompt:='' " />
									</Sequence>										
								</ForceFailure>								

								<!-- Wait for TTS from the last model outputto finish playing out.
								 	 After finishing, enable VAD for a specified duration -->
								<ForceFailure>
									<Sequence>
										<IfThenElse>
											<Fallback>
												<!-- TTS is active if text buffered or TTS being processed/played -->
												<Precondition if="@tts_buffer=='' && @next_tts==''" else="SUCCESS">
													<TTSActiveAction inactive_wait_timeout_sec="0.0" result="{tts_is_active}" return_on_active="SUCCESS" />
												</Precondition>													
											</Fallback>

											<!-- TTS is active -->
											<Sequence>
												<Script code=" antenna_state_req:='model_active' " />
												<GetTimeNowAction now="{end_response_time}" />
												<LogAction level="debug" msg="TTS active" />
											</Sequence>			

											<!-- TTS not active -->								
											<Sequence>
												<!-- Only allow VAD to trigger STT if speech occurs within N second of model output -->
												<IfThenElse>
													<TimeSinceAction time_point="{end_response_time}" comparison="less" duration_sec="10" />
													<Sequence>
														<Script code=" use_vad:=true " />
														<Script code=" antenna_state_req:='waiting_for_user_vad' " />
													</Sequence>
													<Sequence>													
														<Script code=" use_vad:=false " />
														<Script code=" antenna_state_req:='waiting_for_user' " />
													</Sequence>													
												</IfThenElse>												
											</Sequence>											
										</IfThenElse>
									</Sequence>										
								</ForceFailure>

								<!-- Also look for prompt input via the UI input topic (you can use the input_text.sh script for this)	-->
								<Fallback>
									<Precondition if="pending_ui_input !=''" else="FAILURE">
										<Sequence>
											<LogAction level="info" msg="Using pending ui input" arg1="{pending_ui_input}" />
											<Script code=" prompt=pending_ui_input; pending_ui_input='' " />
										</Sequence>											
									</Precondition>
									<UIInputAction action="ck_changed" property="text_input" value="{prompt}"/>
								</Fallback>									

								<!-- Look for either VAD or a wakeword trigger and enable speech-to-text if either occurred -->
								<Sequence>
									<Fallback>
										<Sequence>
											<WakeWordDetectedAction since_sec="2.0" />
											<Script code=" speech_to_text_delay:=0.5 " />
											<LogAction level="info" msg="Wake word triggering STT" />
										</Sequence>							
										<Sequence>
											<Precondition if="use_vad == true" else="FAILURE">
												<Sequence>
													<LogAction level="debug" msg="VAD enabled" />
													<VoiceDetectedAction />
													<Script code=" speech_to_text_delay:=-2.0 " />
													<LogAction level="info" msg="VAD triggering STT" />

												</Sequence>
											</Precondition>
										</Sequence>							
									</Fallback>
									<PauseAudioAction stream_type="fg" />

									<Script code=" antenna_state_req:='listening' " />
									<LogAction level="info" msg="speech_to_text_delay" arg1="{speech_to_text_delay}" />
									<SpeechToTextAction text="{prompt}" max_speech_duration="25"
														start_delay="{speech_to_text_delay}"
														pre_speech_timeout="5" post_speech_timeout="2" />
								</Sequence>							
							</Fallback>

							<!-- ================================== -->
							<!-- Process the prompt using the model -->														
							<!-- ================================== -->

							<LogAction level="info" msg="Using prompt: " arg1="{prompt}" />

							<Script code=" ai_text_to_speak:='' " />
							<Script code=" antenna_state_req:='waiting_for_user' " />

							<!-- Resume current audio playback (if any) if TTS is empty.  If empty, processing
							     stops at this point, and waiting will resume for user input. -->
							<Inverter>
								<Sequence>
									<TextCompareAction text="{prompt}" ck_for="" />
									<ResumeAudioAction stream_type="fg" />
								</Sequence>
							</Inverter>

							<!-- The new input will be passed to the model so cancel any TTS being spoken now and resume
								 the pause done above. -->
							<CancelAudioAction req_id="all" />
							<ResumeAudioAction stream_type="fg" />
							
							<Script code=" use_vad:=false " />
							<Script code=" antenna_state_req:='model_active' " />

							<!-- Call AIAction node until it is finished.  Finished means the final response has been received
								 after any tool calls that were made by the model  -->
							<ReactiveSequence>
								<!-- Buffer any new text generated by the last AIAction tick.  See comments
								     below where TextToSpeechAction is used. -->
								<Script code=" @tts_buffer+=ai_text_to_speak; ai_text_to_speak='' " />

								<!-- Enable the tool call execution sequence in case any are generated by the model. -->
								<Script code=" run_tools:=true " />
								<Script code=" ai_abort:=false " />

								<!-- If the wake word is spoken while processing the AI request, then cancel the request
									 and any TTS triggered by the model -->

								<ForceSuccess>
									<Sequence>
										<Fallback>
											<!--VoiceDetectedAction /-->
											<WakeWordDetectedAction since_sec="1.0" clear="false"/>
											<!-- Also look for prompt input via the UI input topic
												 (you can use the input_text.sh script for this) -->
											<Sequence>
												<!-- SUCCESS if changed (always returns most recent value)-->
												<UIInputAction action="ck_changed" property="text_input" value="{temp_ui_input}"/>
												<Script code=" pending_ui_input=temp_ui_input " />
											</Sequence>												
										</Fallback>

										<Script code=" prompt:='' " />
										<Script code=" run_tools:=false " />
										<Script code=" ai_abort:=true; " />
										<Script code=" @tts_buffer:=''; ai_text_to_speak:='' " />
										<Script code=" cancel_audio:=true " />
										<LogAction level="info" msg="Wake word detected during AIAction, cancelling AIAction" />
									</Sequence>
								</ForceSuccess>

								<AIAction prompt="{prompt}" abort="{ai_abort}" enable_reasoning="{@enable_reasoning}"
												result="{ai_text_to_speak}"	tool_call_name="{tool_call_name}"
												tool_call_args="{tool_call_args}" tool_call_result="{tool_call_result}"
												tool_calls="{tool_calls}" tool_call_results="{tool_call_results}"
												tool_call_timeout_sec="180" system_prompt="{system_prompt}" streaming="false"/>
							</ReactiveSequence>

							<!-- Buffer any new text generated by the final AIAction tick.  See comments
							     below where TextToSpeechAction is used. -->
							<Script code=" @tts_buffer+=ai_text_to_speak; ai_text_to_speak='' " />

							<!-- Get the finish time so we can time how long to enable VAD for a users response (so you the
								 wakeword isn't required) -->
							<GetTimeNowAction now="{end_response_time}" />
						</Sequence>
					</ForceSuccess>
				</KeepRunningUntilFailure>

				<!-- =======================================================================================-->
				<!-- =======================================================================================-->
				<!-- =======================================================================================-->

				<!-- Use a parallel node to execute tool calls from the model.
					 The Keep running and force success nodes are used to keep the sequence running forever.
					 The ToolCallRunnerAction node takes the list of tools to call output by the AIAction node
					 (more than one tool in the case of parallel tool calls), and runs each in parallel using
					 a BT tree created on the fly for each tool call. -->
				<KeepRunningUntilFailure>
					<ForceSuccess>
						<ToolCallRunnerAction run_tools="{run_tools}" parallel_tool_mode="{@parallel_tool_mode}" tool_calls="{tool_calls}"
							tool_call_results="{tool_call_results}" />
					</ForceSuccess>
				</KeepRunningUntilFailure>

				<!-- =======================================================================================-->
				<!-- =======================================================================================-->
				<!-- =======================================================================================-->

				<!-- Use a separate parallel node to manage the antenna state -->
				<KeepRunningUntilFailure>
					<ForceSuccess>
						<Sequence>
							<Precondition if="antenna_state_req != antenna_state_cur" else="SUCCESS">
								<Sequence>
									<LogAction level="info" msg="New antenna state" arg1="{antenna_state_req}" />
									<Precondition if="antenna_state_req == 'waiting_for_user'" else="SUCCESS">
										<Sequence>
											<Script code=" antenna_state_cur:='waiting_for_user' " />
											<AntennaAction rate="2" intensity="100" left_blink_pattern="10100000" right_blink_pattern="00001010" />
										</Sequence>											
									</Precondition>
									<Precondition if="antenna_state_req == 'waiting_for_user_vad'" else="SUCCESS">
										<Sequence>
											<Script code=" antenna_state_cur:='waiting_for_user_vad' " />
											<AntennaAction rate="2" intensity="100" left_blink_pattern="111110" right_blink_pattern="111110" />
										</Sequence>											
									</Precondition>
									<Precondition if="antenna_state_req == 'model_active'" else="SUCCESS">
										<Sequence>
											<Script code=" antenna_state_cur:='model_active' " />
											<AntennaAction rate="0" intensity="10" left_blink_pattern="0011" right_blink_pattern="1100" />
										</Sequence>											
									</Precondition>
									<Precondition if="antenna_state_req == 'listening'" else="SUCCESS">
										<Sequence>
											<Script code=" antenna_state_cur:='listening' " />
											<AntennaAction rate="3" intensity="100" left_blink_pattern="11111111"
												right_blink_pattern="11111111" />									
										</Sequence>											
									</Precondition>
								</Sequence>
							</Precondition>
						</Sequence>
					</ForceSuccess>
				</KeepRunningUntilFailure>

				<!-- =======================================================================================-->
				<!-- =======================================================================================-->
				<!-- =======================================================================================-->

				<!-- Use a separate parallel node to issue TTS requests. This is needed since the text to speak can be
					 generated in chunks by the AIAction node and since the TextToSpeechAction node does not complete
					 in one tick.  For example, the AIAction node may output a text fragment and then other in the next
					 tick.  If the text isn't buffered, then the first fragment might be lost (blackboard variable
					 overwritten). 
					 
					 (Previously, the TextToSpeechAction node was place in the ReactiveSequence where the AIAction node
					 runs.  That actually worked until TextToSpeechAction was refactored to use Behavortree.ROS
					 as a base layer for the tree.  The previous implementation blocked until the current text was
					 sent.  As such, it wasn't possible for the AIAction node to overrun the outputting of the text.)
				-->
				<KeepRunningUntilFailure>
					<ForceSuccess>
						<Sequence>
							<Precondition if="cancel_audio == true" else="SUCCESS">
								<Sequence>
									<Script code=" cancel_audio:=false " />
									<CancelAudioAction req_id="all" />
								</Sequence>									
							</Precondition>

							<LogAction level="debug" msg="TTS loop, tts_buffer: " arg1="{@tts_buffer}" />
							<LogAction level="debug" msg="TTS loop, next_tts:" arg1="{@tts_buffer}" />
							<Script code=" @next_tts=@tts_buffer; @tts_buffer='' " />
							<Precondition if="@next_tts != ''" else="SUCCESS">
								<TextToSpeechAction text="{@next_tts}" />
							</Precondition>								
						</Sequence>										
					</ForceSuccess>										
				</KeepRunningUntilFailure>
			</Parallel>
		</Sequence>			
	</BehaviorTree>


	<!-- =======================================================================================-->
	<!-- =======================================================================================-->
	<!-- =======================================================================================-->

	<!-- The following are subtrees that implement the LLM tool calls.
		 These subtrees are instantiated on the fly by the ToolCallRunnerAction node when a call is
		 made.  The blackboard used for these trees are not connected to the BB used for the main
		 tree.  In cases where one of these subtrees needs to read/write to a BB variable in the main tree,
		 that variable should be stored in the global BB which is common to both trees.  In that case the
		 BB variable should be referenced with a '@' before the name. -->

	<BehaviorTree ID="GetDateAndTime">
        <Sequence>
			<ToolCallTimeAction command="run" args_json="{tool_call_args}" result_json="{tool_call_result}" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="GetPosition">
        <Sequence>
			<ToolCallGetPositionAction command="run" result_json="{tool_call_result}"/>
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="GetCameraFrame">
        <Sequence>
			<GetCameraFrameAction base64_image="{b64_image}" />
			<PlayAudioFileAction file_path="/robot_ws/audio_files/camera_shutter.mp3" stream_type="bg" req_id="3" />
			<ToolCallGetCameraFrameAction command="run" base64_image="{b64_image}" result_json="{tool_call_result}" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="AnalyzeCameraFrame">
        <Sequence>
			<GetCameraFrameAction base64_image="{b64_image}" />
			<PlayAudioFileAction file_path="/robot_ws/audio_files/camera_shutter.mp3" stream_type="bg" req_id="3" />
			<ToolCallAnalyzeCameraFrameAction command="run" enable_reasoning="{@enable_reasoning}" args_json="{tool_call_args}"
			 base64_image="{b64_image}" result_json="{tool_call_result}" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="SayText">
        <Sequence>
			<LogAction level="info" msg="SayText Subtree" arg1="{tool_call_args}" />
			<!-- Parse json containing text to say and store text in BB /-->
			<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/text_to_say" as_type="string" str_output="{text_to_speak}" />
			<Script code=" @tts_buffer+=text_to_speak; text_to_speak='' " />
			<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="MoveRobotMockTest">
        <Sequence>
			<LogAction level="info" msg="MoveRobotMockTest Subtree" arg1="{tool_call_args}" />
			<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="MoveToAbsolute">
        <Sequence>
			<LogAction level="info" msg="MoveToAbsolute Subtree" arg1="{tool_call_args}" />
			<!-- Parse json containing position and store text in BB /-->
			<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/position_and_orientation" as_type="string"
				str_output="{move_to_goal}" />
			<IfThenElse>
				<Nav2NavigateAction goal="{move_to_goal}" />
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed&quot;}'" />
			</IfThenElse>
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="MoveToRelative">
        <Sequence>
			<LogAction level="info" msg="MoveToRelative Subtree" arg1="{tool_call_args}" />
			<!-- Parse json containing position and store text in BB /-->
			<Fallback>
				<Sequence>
					<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/movement_params" as_type="string"
						str_output="{movement_params}" />
					<CopyJsonKeyValueIntoBBAction json_in="{movement_params}" json_key_pointer="/distance" as_type="double"
						double_output="{distance}" />
					<CopyJsonKeyValueIntoBBAction json_in="{movement_params}" json_key_pointer="/heading" as_type="double"
						int_output="{heading}" />
				</Sequence>
				<ForceFailure>
					<Sequence>
						<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed_invalid_parameters&quot;}'" />
						<LogAction level="info" msg="MoveToRelative Subtree - failed, invalid params" />
					</Sequence>						
				</ForceFailure>
			</Fallback>
			<!-- Nav to otherwise -->
			<Sequence>
				<LogAction level="info" msg="MoveToRelative Subtree - using Nav2" />
				<IfThenElse>
					<Nav2NavigateAction goal_relative="{movement_params}" />
					<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
					<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed&quot;}'" />
				</IfThenElse>
			</Sequence>					
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="SpinInPlace">
        <Sequence>
			<LogAction level="info" msg="SpinInPlace Subtree" arg1="{tool_call_args}" />

			<!-- Parse json containing param and store in BB /-->
			<Fallback>
				<Sequence>
					<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/spin_params" as_type="string"
						str_output="{spin_params}" />
					<CopyJsonKeyValueIntoBBAction json_in="{spin_params}" json_key_pointer="/angle" as_type="double"
						double_output="{angle}" />
					<CopyJsonKeyValueIntoBBAction json_in="{spin_params}" json_key_pointer="/rate" as_type="double"
						double_output="{rate}" />
					<Precondition if="rate>0.7 || rate<-0.7" else="SUCCESS">
						<ForceFailure>
							<LogAction level="info" msg="Invalid rate for spin tool call" />
						</ForceFailure>
					</Precondition>
					<Precondition if="rate<0.2 && rate>=0.0" else="SUCCESS">
						<Script code="rate=0.5" />
					</Precondition>
					<Precondition if="rate<0.0 && rate>=-0.2" else="SUCCESS">
						<Script code="rate=-0.5" />
					</Precondition>
				</Sequence>
				<ForceFailure>
					<Sequence>
						<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed_invalid_parameters&quot;}'" />
						<LogAction level="info" msg="SpinInPlace Subtree - failed, invalid params" />
					</Sequence>						
				</ForceFailure>
			</Fallback>

			<IfThenElse>
				<RobotSpin angle="{angle}" velocity="{rate}" />
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed&quot;}'" />
			</IfThenElse>
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="GetMapLocations">
		<!-- Fix - get from a file or other source -->
		<Sequence>
			<SetBlackboard output_key="tool_call_result" value='[{"location": "office tv",
						"x": -0.29, "y": 0.101, "yaw": 180.0},{"location": "playroom tv",
						"x": -4.48, "y": 0.143, "yaw": 0.0},{"location": "amys_door", "x": -8.3, "y": 1.23, "yaw": 180.0},
			{"location": "robot home", "x": 0.55, "y": -0.22, "yaw": 74.0}]'/>
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="AskQuestionAndGetResponse">
        <Sequence>
			<LogAction level="info" msg="AskQuestionAndGetResponse Subtree" arg1="{tool_call_args}" />
			<!-- Parse json containing question to ask and store text in BB /-->
			<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/question" as_type="string"
				str_output="{text_to_speak}" />

			<Script code=" @tts_buffer+=text_to_speak; text_to_speak='' " />

			<!-- Give some time for TTS to become active before waiting for it to finish -->
			<Delay delay_msec="500">
				<!-- Wait for TTS to finish, best effort -->
				<ForceSuccess>
					<!-- TTS is active if text buffered or TTS being processed/played -->
					<Precondition if="@tts_buffer=='' && @next_tts==''" else="SUCCESS">
						<TTSActiveAction inactive_wait_timeout_sec="30.0" result="{tts_is_active}" return_on_active="SUCCESS" />
					</Precondition>						
				</ForceSuccess>		
			</Delay>

			<Script code=" antenna_state_req:='listening' " />
			<Script code=" said:='' " />
		
			<ForceSuccess>
				<SpeechToTextAction text="{said}" max_speech_duration="25" start_delay="0.5" pre_speech_timeout="10" post_speech_timeout="2" />
			</ForceSuccess>

			<Precondition if="said==''" else="SUCCESS">
				<Script code=" said:='<Nothing said>' " />
			</Precondition>

			<Script code=" tool_call_result:='{&quot;result&quot;: &quot;placeholder&quot;}'" />
			<CopyBBValueIntoJsonKeyValueAction json_in_out="{tool_call_result}" json_key_pointer="/result" value="{said}" />
			<Script code=" said:='' " />
			<Script code=" antenna_state_req:='model_active' " />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="DoDelay">
        <Sequence>
			<LogAction level="info" msg="Delay Subtree" arg1="{tool_call_args}" />

			<!-- Parse json containing param and store in BB /-->
			<Fallback>
				<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/delay" as_type="uint"
					uint_output="{delay}" />
				<ForceFailure>
					<Sequence>
						<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed_invalid_parameters&quot;}'" />
						<LogAction level="info" msg="Delay Subtree - failed, invalid params" />
					</Sequence>						
				</ForceFailure>
			</Fallback>

			<Delay delay_msec="{delay}">
				<LogAction level="info" msg="Delay Subtree finished" arg1="{tool_call_args}" />
			</Delay>
			<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="GetDetectedObjects">
        <Sequence>
			<LogAction level="info" msg="GetDetectedObjects Subtree" arg1="{tool_call_args}" />
			<IfThenElse>
				<DetectionGetObjectsAction det="detector1" coord_frame="base_footprint" objects="{obj_json}"/>
				<Script code=" tool_call_result:=obj_json" />
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed&quot;}'" />
			</IfThenElse>
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="WaitForObjectDetected">
        <Sequence>
			<LogAction level="info" msg="WaitForObjectDetected Subtree" arg1="{tool_call_args}" />

			<!-- Parse json containing param and store in BB /-->
			<Fallback>
				<Sequence>
					<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/obj_class" as_type="string"
						str_output="{obj_class}" />
					<LogAction level="info" msg="Using obj_class" arg1="{obj_class}" />
				</Sequence>
				<ForceFailure>
					<Sequence>
						<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed_invalid_parameters&quot;}'" />
						<LogAction level="info" msg="WaitForObjectDetected Subtree - failed, invalid params" />
					</Sequence>						
				</ForceFailure>
			</Fallback>
			<IfThenElse>
				<DetectionWaitForObjectDetectedAction det="detector1" obj_class="{obj_class}" timeout_sec="180.0"/>
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
				<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed&quot;}'" />
			</IfThenElse>
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="SetParallelToolMode">
        <Sequence>
			<LogAction level="info" msg="SetParallelToolMode Subtree" arg1="{tool_call_args}" />

			<!-- Parse json containing param and store in BB /-->
			<Fallback>
				<Sequence>
					<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/mode" as_type="string"
						str_output="{@parallel_tool_mode}" />
					<LogAction level="info" msg="Using parallel tool mode" arg1="{@parallel_tool_mode}" />
				</Sequence>
				<ForceFailure>
					<Sequence>
						<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed_invalid_parameters&quot;}'" />
						<LogAction level="info" msg="SetParallelToolMode Subtree - failed, invalid params" />
					</Sequence>						
				</ForceFailure>
			</Fallback>
			<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
		</Sequence>
    </BehaviorTree>

	<BehaviorTree ID="SetReasoningMode">
        <Sequence>
			<LogAction level="info" msg="SetReasoningMode Subtree" arg1="{tool_call_args}" />

			<!-- Parse json containing param and store in BB /-->
			<Fallback>
				<Sequence>
					<CopyJsonKeyValueIntoBBAction json_in="{tool_call_args}" json_key_pointer="/enable_reasoning"
						as_type="bool" bool_output="{@enable_reasoning}" />
				</Sequence>
				<ForceFailure>
					<Sequence>
						<Script code=" tool_call_result:='{&quot;result&quot;: &quot;failed_invalid_parameters&quot;}'" />
						<LogAction level="info" msg="SetReasoningMode Subtree - failed, invalid params" />
					</Sequence>						
				</ForceFailure>
			</Fallback>
			<Script code=" tool_call_result:='{&quot;result&quot;: &quot;success&quot;}'" />
		</Sequence>
    </BehaviorTree>

</root>
