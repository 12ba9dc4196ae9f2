# ss2d_proto: the generated protobuf and gRPC code of proto/ss2d/brain/v1.
set(SS2D_PROTOS
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/params.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/sensors.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/commands.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/session.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/admin.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/recording.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/strategy_params.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/strategy.proto)
set(SS2D_GRPC_PROTOS
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/session.proto
    ${CMAKE_CURRENT_SOURCE_DIR}/ss2d/brain/v1/admin.proto)

set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(MAKE_DIRECTORY ${GEN_DIR})
get_target_property(GRPC_CPP_PLUGIN gRPC::grpc_cpp_plugin LOCATION)

set(GEN_SRCS)
foreach(proto ${SS2D_PROTOS})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${proto})
  string(REGEX REPLACE "\\.proto$" "" base ${rel})
  set(outs ${GEN_DIR}/${base}.pb.cc ${GEN_DIR}/${base}.pb.h)
  set(grpc_args)
  if(proto IN_LIST SS2D_GRPC_PROTOS)
    list(APPEND outs ${GEN_DIR}/${base}.grpc.pb.cc ${GEN_DIR}/${base}.grpc.pb.h)
    set(grpc_args --grpc_out=${GEN_DIR} --plugin=protoc-gen-grpc=${GRPC_CPP_PLUGIN})
  endif()
  add_custom_command(
    OUTPUT ${outs}
    COMMAND protobuf::protoc
    ARGS -I${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${GEN_DIR} ${grpc_args} ${proto}
    DEPENDS ${proto} protobuf::protoc
    COMMENT "protoc ${rel}")
  list(FILTER outs INCLUDE REGEX "\\.cc$")
  list(APPEND GEN_SRCS ${outs})
endforeach()

add_library(ss2d_proto STATIC ${GEN_SRCS})
target_include_directories(ss2d_proto PUBLIC ${GEN_DIR})
target_link_libraries(ss2d_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
