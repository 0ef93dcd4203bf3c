; ModuleID = 'kernel'
source_filename = "kernel"
target datalayout = "e-m:e-p270:32:32-p271:32:32-p272:64:64-i64:64-f80:128-n8:16:32:64-S128"
target triple = "x86_64-pc-linux-gnu"

%struct.RuntimeContext.7 = type { i8*, %struct.LLVMRuntime.6*, i32, i64* }
%struct.LLVMRuntime.6 = type { %struct.PreallocatedMemoryChunk.1, %struct.PreallocatedMemoryChunk.1, i8* (i8*, i64, i64)*, void (i8*)*, void (i8*, ...)*, i32 (i8*, i64, i8*, %struct.__va_list_tag.2*)*, i8*, [512 x i8*], [512 x i64], i8*, void (i8*, i32, i32, i8*, void (i8*, i32, i32)*)*, [1024 x %struct.ListManager.3*], [1024 x %struct.NodeManager.4*], [1024 x i8*], i8*, %struct.RandState.5*, i8*, void (i8*, i8*)*, void (i8*)*, [2048 x i8], [32 x i64], i32, i64, i8*, i32, i32, i64 }
%struct.PreallocatedMemoryChunk.1 = type { i8*, i8*, i64 }
%struct.__va_list_tag.2 = type { i32, i32, i8*, i8* }
%struct.ListManager.3 = type { [131072 x i8*], i64, i64, i32, i32, i32, %struct.LLVMRuntime.6* }
%struct.NodeManager.4 = type <{ %struct.LLVMRuntime.6*, i32, i32, i32, i32, %struct.ListManager.3*, %struct.ListManager.3*, %struct.ListManager.3*, i32, [4 x i8] }>
%struct.RandState.5 = type { i32, i32, i32, i32, i32 }

; Function Attrs: nofree nosync nounwind
define void @_substep_kernel_c92_0_kernel_0_serial(%struct.RuntimeContext.7* %context) local_unnamed_addr #0 {
entry:
  %0 = bitcast %struct.RuntimeContext.7* %context to { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }**
  %1 = load { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }*, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }** %0, align 8
  %2 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 0
  %3 = load i32, i32* %2, align 4
  %4 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 1
  %5 = load float, float* %4, align 4
  %6 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 2
  %7 = load float, float* %6, align 4
  %8 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 4, i32 0
  %9 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 4, i32 2
  %10 = load float, float* %9, align 4
  %11 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 5, i32 0
  %12 = bitcast float* %8 to <2 x float>*
  %13 = load <2 x float>, <2 x float>* %12, align 4
  %14 = bitcast float* %11 to <2 x float>*
  %15 = load <2 x float>, <2 x float>* %14, align 4
  %16 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 5, i32 2
  %17 = load float, float* %16, align 4
  %18 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 6
  %19 = load float, float* %18, align 4
  %20 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 7
  %21 = load i32, i32* %20, align 4
  %22 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 8
  %23 = load float, float* %22, align 4
  %24 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 9
  %25 = load float, float* %24, align 4
  %26 = icmp sgt i32 %3, 0
  br i1 %26, label %for_loop_body.lr.ph, label %after_for

for_loop_body.lr.ph:                              ; preds = %entry
  %27 = getelementptr { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }, { i32, float, float, float, { float, float, float }, { float, float, float }, float, i32, float, float }* %1, i64 0, i32 3
  %28 = load float, float* %27, align 4
  %29 = getelementptr inbounds %struct.RuntimeContext.7, %struct.RuntimeContext.7* %context, i64 0, i32 1
  %30 = fmul reassoc ninf nsz float %28, %5
  %wide.trip.count3788 = zext i32 %3 to i64
  %31 = insertelement <2 x float> poison, float %7, i64 0
  %32 = shufflevector <2 x float> %31, <2 x float> poison, <2 x i32> zeroinitializer
  %33 = insertelement <2 x float> poison, float %5, i64 0
  %34 = shufflevector <2 x float> %33, <2 x float> poison, <2 x i32> zeroinitializer
  %35 = mul nuw nsw i64 %wide.trip.count3788, 12
  br label %for_loop_body

for_loop_body:                                    ; preds = %for_loop_body.lr.ph, %after_if
  %lsr.iv4320 = phi i64 [ 45056, %for_loop_body.lr.ph ], [ %lsr.iv.next4321, %after_if ]
  %lsr.iv4290 = phi i64 [ 0, %for_loop_body.lr.ph ], [ %lsr.iv.next4291, %after_if ]
  %36 = load %struct.LLVMRuntime.6*, %struct.LLVMRuntime.6** %29, align 8
  %37 = getelementptr inbounds %struct.LLVMRuntime.6, %struct.LLVMRuntime.6* %36, i64 0, i32 7, i64 0
  %38 = load i8*, i8** %37, align 8
  %scevgep4315 = getelementptr i8, i8* %38, i64 %lsr.iv4290
  %scevgep43154316 = bitcast i8* %scevgep4315 to <2 x float>*
  %39 = load <2 x float>, <2 x float>* %scevgep43154316, align 4
  %scevgep43174318 = bitcast i8* %scevgep4315 to float*
  %scevgep4319 = getelementptr float, float* %scevgep43174318, i64 2
  %40 = load float, float* %scevgep4319, align 4
  %scevgep4309 = getelementptr <2 x float>, <2 x float>* %scevgep43154316, i64 1536
  store <2 x float> %39, <2 x float>* %scevgep4309, align 4
  %scevgep4312 = getelementptr float, float* %scevgep43174318, i64 3074
  store float %40, float* %scevgep4312, align 4
  %scevgep4322 = getelementptr i8, i8* %38, i64 %lsr.iv4320
  %scevgep43224323 = bitcast i8* %scevgep4322 to i32*
  %41 = load i32, i32* %scevgep43224323, align 4
  %42 = icmp sgt i32 %41, -1
  br i1 %42, label %true_block, label %false_block

after_for.loopexit:                               ; preds = %after_if
  br label %after_for

after_for:                                        ; preds = %after_for.loopexit, %entry
  %43 = fmul reassoc ninf nsz float %5, %5
  %44 = fdiv reassoc ninf nsz float 1.000000e+00, %43
  %45 = getelementptr inbounds %struct.RuntimeContext.7, %struct.RuntimeContext.7* %context, i64 0, i32 1
  %46 = load %struct.LLVMRuntime.6*, %struct.LLVMRuntime.6** %45, align 8
  %47 = getelementptr inbounds %struct.LLVMRuntime.6, %struct.LLVMRuntime.6* %46, i64 0, i32 7, i64 0
  %48 = load i8*, i8** %47, align 8
  %getch.i637 = getelementptr i8, i8* %48, i64 208896
  %49 = bitcast i8* %getch.i637 to i32*
  %50 = load i32, i32* %49, align 4
  %51 = getelementptr i8, i8* %48, i64 208900
  %52 = bitcast i8* %51 to i32*
  %53 = load i32, i32* %52, align 4
  %54 = icmp slt i32 %50, %53
  br i1 %54, label %for_loop_body1.lr.ph, label %after_for3

for_loop_body1.lr.ph:                             ; preds = %after_for
  %getch.i628 = getelementptr i8, i8* %48, i64 40960
  %getch.i623 = getelementptr i8, i8* %48, i64 143360
  %55 = sext i32 %50 to i64
  %wide.trip.count3783 = sext i32 %53 to i64
  br label %for_loop_body1

true_block:                                       ; preds = %for_loop_body
  %.not295 = icmp eq i32 %41, 0
  %56 = select reassoc ninf nsz i1 %.not295, float %10, float %17
  %57 = insertelement <2 x i1> poison, i1 %.not295, i64 0
  %58 = shufflevector <2 x i1> %57, <2 x i1> poison, <2 x i32> zeroinitializer
  %59 = select <2 x i1> %58, <2 x float> %13, <2 x float> %15
  %scevgep4303 = getelementptr <2 x float>, <2 x float>* %scevgep43154316, i64 6144
  %60 = load <2 x float>, <2 x float>* %scevgep4303, align 4
  %scevgep4306 = getelementptr float, float* %scevgep43174318, i64 12290
  %61 = load float, float* %scevgep4306, align 4
  %62 = fadd reassoc ninf nsz <2 x float> %60, %59
  %63 = fadd reassoc ninf nsz float %61, %56
  br label %after_if

false_block:                                      ; preds = %for_loop_body
  %scevgep4300 = getelementptr float, float* %scevgep43174318, i64 6146
  %64 = load float, float* %scevgep4300, align 4
  %65 = fmul reassoc ninf nsz float %64, %7
  %66 = fsub reassoc ninf nsz float %65, %30
  store float %66, float* %scevgep4300, align 4
  %scevgep4297 = getelementptr <2 x float>, <2 x float>* %scevgep43154316, i64 3072
  %67 = load <2 x float>, <2 x float>* %scevgep4297, align 4
  %68 = fmul reassoc ninf nsz <2 x float> %67, %32
  store <2 x float> %68, <2 x float>* %scevgep4297, align 4
  %69 = fmul reassoc ninf nsz <2 x float> %68, %34
  %70 = fmul reassoc ninf nsz float %66, %5
  %71 = fadd reassoc ninf nsz <2 x float> %69, %39
  %72 = fadd reassoc ninf nsz float %70, %40
  br label %after_if

after_if:                                         ; preds = %false_block, %true_block
  %storemerge = phi float [ %72, %false_block ], [ %63, %true_block ]
  %73 = phi <2 x float> [ %71, %false_block ], [ %62, %true_block ]
  store <2 x float> %73, <2 x float>* %scevgep43154316, align 4
  store float %storemerge, float* %scevgep4319, align 4
  %lsr.iv.next4291 = add nuw nsw i64 %lsr.iv4290, 12
  %lsr.iv.next4321 = add nuw nsw i64 %lsr.iv4320, 4
  %exitcond3789.not = icmp eq i64 %35, %lsr.iv.next4291
  br i1 %exitcond3789.not, label %after_for.loopexit, label %for_loop_body

for_loop_body1:                                   ; preds = %for_loop_body1.lr.ph, %after_if10
  %indvars.iv3780 = phi i64 [ %55, %for_loop_body1.lr.ph ], [ %indvars.iv.next3781, %after_if10 ]
  %74 = shl i64 %indvars.iv3780, 3
  %scevgep4282 = getelementptr i8, i8* %getch.i623, i64 %74
  %scevgep42824283 = bitcast i8* %scevgep4282 to i32*
  %scevgep4284 = getelementptr i32, i32* %scevgep42824283, i64 -16384
  %75 = load i32, i32* %scevgep4284, align 4
  %scevgep4281 = getelementptr i32, i32* %scevgep42824283, i64 -16383
  %76 = load i32, i32* %scevgep4281, align 4
  %77 = sext i32 %75 to i64
  %78 = shl nsw i64 %77, 2
  %79 = getelementptr inbounds i8, i8* %getch.i628, i64 %78
  %80 = bitcast i8* %79 to float*
  %81 = load float, float* %80, align 4
  %82 = sext i32 %76 to i64
  %83 = shl nsw i64 %82, 2
  %84 = getelementptr inbounds i8, i8* %getch.i628, i64 %83
  %85 = bitcast i8* %84 to float*
  %86 = load float, float* %85, align 4
  %87 = fadd reassoc ninf nsz float %86, %81
  %88 = mul nsw i64 %77, 12
  %89 = getelementptr inbounds i8, i8* %48, i64 %88
  %getch.i626 = getelementptr i8, i8* %89, i64 8
  %90 = bitcast i8* %getch.i626 to float*
  %91 = load float, float* %90, align 4
  %92 = mul nsw i64 %82, 12
  %93 = getelementptr inbounds i8, i8* %48, i64 %92
  %getch.i624 = getelementptr i8, i8* %93, i64 8
  %94 = bitcast i8* %getch.i624 to float*
  %95 = load float, float* %94, align 4
  %96 = bitcast i8* %89 to <2 x float>*
  %97 = load <2 x float>, <2 x float>* %96, align 4
  %98 = bitcast i8* %93 to <2 x float>*
  %99 = load <2 x float>, <2 x float>* %98, align 4
  %100 = fsub reassoc ninf nsz <2 x float> %97, %99
  %101 = fsub reassoc ninf nsz float %91, %95
  %102 = fmul reassoc ninf nsz <2 x float> %100, %100
  %103 = fmul reassoc ninf nsz float %101, %101
  %shift = shufflevector <2 x float> %102, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %104 = fadd reassoc ninf nsz <2 x float> %shift, %102
  %105 = extractelement <2 x float> %104, i64 0
  %106 = fadd reassoc ninf nsz float %105, %103
  %107 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %106)
  %108 = fcmp reassoc ninf nsz ogt float %87, 0.000000e+00
  %109 = fcmp reassoc ninf nsz ogt float %107, 0x3E112E0BE0000000
  %.0219 = select i1 %108, i1 %109, i1 false
  br i1 %.0219, label %true_block8, label %after_if10

after_for3.loopexit:                              ; preds = %after_if10
  br label %after_for3

after_for3:                                       ; preds = %after_for3.loopexit, %after_for
  %110 = getelementptr i8, i8* %48, i64 208904
  %111 = bitcast i8* %110 to i32*
  %112 = load i32, i32* %111, align 4
  %113 = icmp slt i32 %53, %112
  br i1 %113, label %for_loop_body15.lr.ph, label %after_for17

for_loop_body15.lr.ph:                            ; preds = %after_for3
  %getch.i619 = getelementptr i8, i8* %48, i64 40960
  %getch.i614 = getelementptr i8, i8* %48, i64 143360
  %114 = sext i32 %53 to i64
  %wide.trip.count3778 = sext i32 %112 to i64
  br label %for_loop_body15

true_block8:                                      ; preds = %for_loop_body1
  %115 = shl i64 %indvars.iv3780, 2
  %scevgep4285 = getelementptr i8, i8* %getch.i623, i64 %115
  %scevgep42854286 = bitcast i8* %scevgep4285 to float*
  %116 = load float, float* %scevgep42854286, align 4
  %neg11 = fsub reassoc ninf nsz float %116, %107
  %scevgep4289 = getelementptr float, float* %scevgep42854286, i64 8192
  %117 = load float, float* %scevgep4289, align 4
  %118 = fmul reassoc ninf nsz float %117, %44
  %119 = fadd reassoc ninf nsz float %118, %87
  %120 = fdiv reassoc ninf nsz float %neg11, %119
  %121 = fdiv reassoc ninf nsz float %120, %107
  %122 = fmul reassoc ninf nsz float %121, %101
  %123 = fmul reassoc ninf nsz float %122, %81
  %124 = fadd reassoc ninf nsz float %123, %91
  store float %124, float* %90, align 4
  %125 = load float, float* %94, align 4
  %126 = insertelement <2 x float> poison, float %121, i64 0
  %127 = shufflevector <2 x float> %126, <2 x float> poison, <2 x i32> zeroinitializer
  %128 = fmul reassoc ninf nsz <2 x float> %127, %100
  %129 = insertelement <2 x float> poison, float %81, i64 0
  %130 = shufflevector <2 x float> %129, <2 x float> poison, <2 x i32> zeroinitializer
  %131 = fmul reassoc ninf nsz <2 x float> %128, %130
  %132 = fadd reassoc ninf nsz <2 x float> %131, %97
  store <2 x float> %132, <2 x float>* %96, align 4
  %133 = load float, float* %85, align 4
  %134 = load <2 x float>, <2 x float>* %98, align 4
  %135 = insertelement <2 x float> poison, float %133, i64 0
  %136 = shufflevector <2 x float> %135, <2 x float> poison, <2 x i32> zeroinitializer
  %137 = fmul reassoc ninf nsz <2 x float> %128, %136
  %138 = fsub reassoc ninf nsz <2 x float> %134, %137
  %139 = fmul reassoc ninf nsz float %122, %133
  %140 = fsub reassoc ninf nsz float %125, %139
  store <2 x float> %138, <2 x float>* %98, align 4
  store float %140, float* %94, align 4
  br label %after_if10

after_if10:                                       ; preds = %for_loop_body1, %true_block8
  %indvars.iv.next3781 = add nsw i64 %indvars.iv3780, 1
  %exitcond3784.not = icmp eq i64 %wide.trip.count3783, %indvars.iv.next3781
  br i1 %exitcond3784.not, label %after_for3.loopexit, label %for_loop_body1

for_loop_body15:                                  ; preds = %for_loop_body15.lr.ph, %after_if24
  %indvars.iv3775 = phi i64 [ %114, %for_loop_body15.lr.ph ], [ %indvars.iv.next3776, %after_if24 ]
  %141 = shl i64 %indvars.iv3775, 3
  %scevgep4271 = getelementptr i8, i8* %getch.i614, i64 %141
  %scevgep42714272 = bitcast i8* %scevgep4271 to i32*
  %scevgep4273 = getelementptr i32, i32* %scevgep42714272, i64 -16384
  %142 = load i32, i32* %scevgep4273, align 4
  %scevgep4270 = getelementptr i32, i32* %scevgep42714272, i64 -16383
  %143 = load i32, i32* %scevgep4270, align 4
  %144 = sext i32 %142 to i64
  %145 = shl nsw i64 %144, 2
  %146 = getelementptr inbounds i8, i8* %getch.i619, i64 %145
  %147 = bitcast i8* %146 to float*
  %148 = load float, float* %147, align 4
  %149 = sext i32 %143 to i64
  %150 = shl nsw i64 %149, 2
  %151 = getelementptr inbounds i8, i8* %getch.i619, i64 %150
  %152 = bitcast i8* %151 to float*
  %153 = load float, float* %152, align 4
  %154 = fadd reassoc ninf nsz float %153, %148
  %155 = mul nsw i64 %144, 12
  %156 = getelementptr inbounds i8, i8* %48, i64 %155
  %getch.i617 = getelementptr i8, i8* %156, i64 8
  %157 = bitcast i8* %getch.i617 to float*
  %158 = load float, float* %157, align 4
  %159 = mul nsw i64 %149, 12
  %160 = getelementptr inbounds i8, i8* %48, i64 %159
  %getch.i615 = getelementptr i8, i8* %160, i64 8
  %161 = bitcast i8* %getch.i615 to float*
  %162 = load float, float* %161, align 4
  %163 = bitcast i8* %156 to <2 x float>*
  %164 = load <2 x float>, <2 x float>* %163, align 4
  %165 = bitcast i8* %160 to <2 x float>*
  %166 = load <2 x float>, <2 x float>* %165, align 4
  %167 = fsub reassoc ninf nsz <2 x float> %164, %166
  %168 = fsub reassoc ninf nsz float %158, %162
  %169 = fmul reassoc ninf nsz <2 x float> %167, %167
  %170 = fmul reassoc ninf nsz float %168, %168
  %shift3791 = shufflevector <2 x float> %169, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %171 = fadd reassoc ninf nsz <2 x float> %shift3791, %169
  %172 = extractelement <2 x float> %171, i64 0
  %173 = fadd reassoc ninf nsz float %172, %170
  %174 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %173)
  %175 = fcmp reassoc ninf nsz ogt float %154, 0.000000e+00
  %176 = fcmp reassoc ninf nsz ogt float %174, 0x3E112E0BE0000000
  %.0217 = select i1 %175, i1 %176, i1 false
  br i1 %.0217, label %true_block22, label %after_if24

after_for17.loopexit:                             ; preds = %after_if24
  br label %after_for17

after_for17:                                      ; preds = %after_for17.loopexit, %after_for3
  %177 = getelementptr i8, i8* %48, i64 208908
  %178 = bitcast i8* %177 to i32*
  %179 = load i32, i32* %178, align 4
  %180 = icmp slt i32 %112, %179
  br i1 %180, label %for_loop_body29.lr.ph, label %after_for31

for_loop_body29.lr.ph:                            ; preds = %after_for17
  %getch.i610 = getelementptr i8, i8* %48, i64 40960
  %getch.i605 = getelementptr i8, i8* %48, i64 143360
  %181 = sext i32 %112 to i64
  %wide.trip.count3773 = sext i32 %179 to i64
  br label %for_loop_body29

true_block22:                                     ; preds = %for_loop_body15
  %182 = shl i64 %indvars.iv3775, 2
  %scevgep4274 = getelementptr i8, i8* %getch.i614, i64 %182
  %scevgep42744275 = bitcast i8* %scevgep4274 to float*
  %183 = load float, float* %scevgep42744275, align 4
  %neg25 = fsub reassoc ninf nsz float %183, %174
  %scevgep4278 = getelementptr float, float* %scevgep42744275, i64 8192
  %184 = load float, float* %scevgep4278, align 4
  %185 = fmul reassoc ninf nsz float %184, %44
  %186 = fadd reassoc ninf nsz float %185, %154
  %187 = fdiv reassoc ninf nsz float %neg25, %186
  %188 = fdiv reassoc ninf nsz float %187, %174
  %189 = fmul reassoc ninf nsz float %188, %168
  %190 = fmul reassoc ninf nsz float %189, %148
  %191 = fadd reassoc ninf nsz float %190, %158
  store float %191, float* %157, align 4
  %192 = load float, float* %161, align 4
  %193 = insertelement <2 x float> poison, float %188, i64 0
  %194 = shufflevector <2 x float> %193, <2 x float> poison, <2 x i32> zeroinitializer
  %195 = fmul reassoc ninf nsz <2 x float> %194, %167
  %196 = insertelement <2 x float> poison, float %148, i64 0
  %197 = shufflevector <2 x float> %196, <2 x float> poison, <2 x i32> zeroinitializer
  %198 = fmul reassoc ninf nsz <2 x float> %195, %197
  %199 = fadd reassoc ninf nsz <2 x float> %198, %164
  store <2 x float> %199, <2 x float>* %163, align 4
  %200 = load float, float* %152, align 4
  %201 = load <2 x float>, <2 x float>* %165, align 4
  %202 = insertelement <2 x float> poison, float %200, i64 0
  %203 = shufflevector <2 x float> %202, <2 x float> poison, <2 x i32> zeroinitializer
  %204 = fmul reassoc ninf nsz <2 x float> %195, %203
  %205 = fsub reassoc ninf nsz <2 x float> %201, %204
  %206 = fmul reassoc ninf nsz float %189, %200
  %207 = fsub reassoc ninf nsz float %192, %206
  store <2 x float> %205, <2 x float>* %165, align 4
  store float %207, float* %161, align 4
  br label %after_if24

after_if24:                                       ; preds = %for_loop_body15, %true_block22
  %indvars.iv.next3776 = add nsw i64 %indvars.iv3775, 1
  %exitcond3779.not = icmp eq i64 %wide.trip.count3778, %indvars.iv.next3776
  br i1 %exitcond3779.not, label %after_for17.loopexit, label %for_loop_body15

for_loop_body29:                                  ; preds = %for_loop_body29.lr.ph, %after_if38
  %indvars.iv3770 = phi i64 [ %181, %for_loop_body29.lr.ph ], [ %indvars.iv.next3771, %after_if38 ]
  %208 = shl i64 %indvars.iv3770, 3
  %scevgep4260 = getelementptr i8, i8* %getch.i605, i64 %208
  %scevgep42604261 = bitcast i8* %scevgep4260 to i32*
  %scevgep4262 = getelementptr i32, i32* %scevgep42604261, i64 -16384
  %209 = load i32, i32* %scevgep4262, align 4
  %scevgep4259 = getelementptr i32, i32* %scevgep42604261, i64 -16383
  %210 = load i32, i32* %scevgep4259, align 4
  %211 = sext i32 %209 to i64
  %212 = shl nsw i64 %211, 2
  %213 = getelementptr inbounds i8, i8* %getch.i610, i64 %212
  %214 = bitcast i8* %213 to float*
  %215 = load float, float* %214, align 4
  %216 = sext i32 %210 to i64
  %217 = shl nsw i64 %216, 2
  %218 = getelementptr inbounds i8, i8* %getch.i610, i64 %217
  %219 = bitcast i8* %218 to float*
  %220 = load float, float* %219, align 4
  %221 = fadd reassoc ninf nsz float %220, %215
  %222 = mul nsw i64 %211, 12
  %223 = getelementptr inbounds i8, i8* %48, i64 %222
  %getch.i608 = getelementptr i8, i8* %223, i64 8
  %224 = bitcast i8* %getch.i608 to float*
  %225 = load float, float* %224, align 4
  %226 = mul nsw i64 %216, 12
  %227 = getelementptr inbounds i8, i8* %48, i64 %226
  %getch.i606 = getelementptr i8, i8* %227, i64 8
  %228 = bitcast i8* %getch.i606 to float*
  %229 = load float, float* %228, align 4
  %230 = bitcast i8* %223 to <2 x float>*
  %231 = load <2 x float>, <2 x float>* %230, align 4
  %232 = bitcast i8* %227 to <2 x float>*
  %233 = load <2 x float>, <2 x float>* %232, align 4
  %234 = fsub reassoc ninf nsz <2 x float> %231, %233
  %235 = fsub reassoc ninf nsz float %225, %229
  %236 = fmul reassoc ninf nsz <2 x float> %234, %234
  %237 = fmul reassoc ninf nsz float %235, %235
  %shift3792 = shufflevector <2 x float> %236, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %238 = fadd reassoc ninf nsz <2 x float> %shift3792, %236
  %239 = extractelement <2 x float> %238, i64 0
  %240 = fadd reassoc ninf nsz float %239, %237
  %241 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %240)
  %242 = fcmp reassoc ninf nsz ogt float %221, 0.000000e+00
  %243 = fcmp reassoc ninf nsz ogt float %241, 0x3E112E0BE0000000
  %.0215 = select i1 %242, i1 %243, i1 false
  br i1 %.0215, label %true_block36, label %after_if38

after_for31.loopexit:                             ; preds = %after_if38
  br label %after_for31

after_for31:                                      ; preds = %after_for31.loopexit, %after_for17
  %244 = getelementptr i8, i8* %48, i64 208912
  %245 = bitcast i8* %244 to i32*
  %246 = load i32, i32* %245, align 4
  %247 = icmp slt i32 %179, %246
  br i1 %247, label %for_loop_body43.lr.ph, label %after_for45

for_loop_body43.lr.ph:                            ; preds = %after_for31
  %getch.i601 = getelementptr i8, i8* %48, i64 40960
  %getch.i596 = getelementptr i8, i8* %48, i64 143360
  %248 = sext i32 %179 to i64
  %wide.trip.count3768 = sext i32 %246 to i64
  br label %for_loop_body43

true_block36:                                     ; preds = %for_loop_body29
  %249 = shl i64 %indvars.iv3770, 2
  %scevgep4263 = getelementptr i8, i8* %getch.i605, i64 %249
  %scevgep42634264 = bitcast i8* %scevgep4263 to float*
  %250 = load float, float* %scevgep42634264, align 4
  %neg39 = fsub reassoc ninf nsz float %250, %241
  %scevgep4267 = getelementptr float, float* %scevgep42634264, i64 8192
  %251 = load float, float* %scevgep4267, align 4
  %252 = fmul reassoc ninf nsz float %251, %44
  %253 = fadd reassoc ninf nsz float %252, %221
  %254 = fdiv reassoc ninf nsz float %neg39, %253
  %255 = fdiv reassoc ninf nsz float %254, %241
  %256 = fmul reassoc ninf nsz float %255, %235
  %257 = fmul reassoc ninf nsz float %256, %215
  %258 = fadd reassoc ninf nsz float %257, %225
  store float %258, float* %224, align 4
  %259 = load float, float* %228, align 4
  %260 = insertelement <2 x float> poison, float %255, i64 0
  %261 = shufflevector <2 x float> %260, <2 x float> poison, <2 x i32> zeroinitializer
  %262 = fmul reassoc ninf nsz <2 x float> %261, %234
  %263 = insertelement <2 x float> poison, float %215, i64 0
  %264 = shufflevector <2 x float> %263, <2 x float> poison, <2 x i32> zeroinitializer
  %265 = fmul reassoc ninf nsz <2 x float> %262, %264
  %266 = fadd reassoc ninf nsz <2 x float> %265, %231
  store <2 x float> %266, <2 x float>* %230, align 4
  %267 = load float, float* %219, align 4
  %268 = load <2 x float>, <2 x float>* %232, align 4
  %269 = insertelement <2 x float> poison, float %267, i64 0
  %270 = shufflevector <2 x float> %269, <2 x float> poison, <2 x i32> zeroinitializer
  %271 = fmul reassoc ninf nsz <2 x float> %262, %270
  %272 = fsub reassoc ninf nsz <2 x float> %268, %271
  %273 = fmul reassoc ninf nsz float %256, %267
  %274 = fsub reassoc ninf nsz float %259, %273
  store <2 x float> %272, <2 x float>* %232, align 4
  store float %274, float* %228, align 4
  br label %after_if38

after_if38:                                       ; preds = %for_loop_body29, %true_block36
  %indvars.iv.next3771 = add nsw i64 %indvars.iv3770, 1
  %exitcond3774.not = icmp eq i64 %wide.trip.count3773, %indvars.iv.next3771
  br i1 %exitcond3774.not, label %after_for31.loopexit, label %for_loop_body29

for_loop_body43:                                  ; preds = %for_loop_body43.lr.ph, %after_if52
  %indvars.iv3765 = phi i64 [ %248, %for_loop_body43.lr.ph ], [ %indvars.iv.next3766, %after_if52 ]
  %275 = shl i64 %indvars.iv3765, 3
  %scevgep4249 = getelementptr i8, i8* %getch.i596, i64 %275
  %scevgep42494250 = bitcast i8* %scevgep4249 to i32*
  %scevgep4251 = getelementptr i32, i32* %scevgep42494250, i64 -16384
  %276 = load i32, i32* %scevgep4251, align 4
  %scevgep4248 = getelementptr i32, i32* %scevgep42494250, i64 -16383
  %277 = load i32, i32* %scevgep4248, align 4
  %278 = sext i32 %276 to i64
  %279 = shl nsw i64 %278, 2
  %280 = getelementptr inbounds i8, i8* %getch.i601, i64 %279
  %281 = bitcast i8* %280 to float*
  %282 = load float, float* %281, align 4
  %283 = sext i32 %277 to i64
  %284 = shl nsw i64 %283, 2
  %285 = getelementptr inbounds i8, i8* %getch.i601, i64 %284
  %286 = bitcast i8* %285 to float*
  %287 = load float, float* %286, align 4
  %288 = fadd reassoc ninf nsz float %287, %282
  %289 = mul nsw i64 %278, 12
  %290 = getelementptr inbounds i8, i8* %48, i64 %289
  %getch.i599 = getelementptr i8, i8* %290, i64 8
  %291 = bitcast i8* %getch.i599 to float*
  %292 = load float, float* %291, align 4
  %293 = mul nsw i64 %283, 12
  %294 = getelementptr inbounds i8, i8* %48, i64 %293
  %getch.i597 = getelementptr i8, i8* %294, i64 8
  %295 = bitcast i8* %getch.i597 to float*
  %296 = load float, float* %295, align 4
  %297 = bitcast i8* %290 to <2 x float>*
  %298 = load <2 x float>, <2 x float>* %297, align 4
  %299 = bitcast i8* %294 to <2 x float>*
  %300 = load <2 x float>, <2 x float>* %299, align 4
  %301 = fsub reassoc ninf nsz <2 x float> %298, %300
  %302 = fsub reassoc ninf nsz float %292, %296
  %303 = fmul reassoc ninf nsz <2 x float> %301, %301
  %304 = fmul reassoc ninf nsz float %302, %302
  %shift3793 = shufflevector <2 x float> %303, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %305 = fadd reassoc ninf nsz <2 x float> %shift3793, %303
  %306 = extractelement <2 x float> %305, i64 0
  %307 = fadd reassoc ninf nsz float %306, %304
  %308 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %307)
  %309 = fcmp reassoc ninf nsz ogt float %288, 0.000000e+00
  %310 = fcmp reassoc ninf nsz ogt float %308, 0x3E112E0BE0000000
  %.0213 = select i1 %309, i1 %310, i1 false
  br i1 %.0213, label %true_block50, label %after_if52

after_for45.loopexit:                             ; preds = %after_if52
  br label %after_for45

after_for45:                                      ; preds = %after_for45.loopexit, %after_for31
  %311 = getelementptr i8, i8* %48, i64 208916
  %312 = bitcast i8* %311 to i32*
  %313 = load i32, i32* %312, align 4
  %314 = icmp slt i32 %246, %313
  br i1 %314, label %for_loop_body57.lr.ph, label %after_for59

for_loop_body57.lr.ph:                            ; preds = %after_for45
  %getch.i592 = getelementptr i8, i8* %48, i64 40960
  %getch.i587 = getelementptr i8, i8* %48, i64 143360
  %315 = sext i32 %246 to i64
  %wide.trip.count3763 = sext i32 %313 to i64
  br label %for_loop_body57

true_block50:                                     ; preds = %for_loop_body43
  %316 = shl i64 %indvars.iv3765, 2
  %scevgep4252 = getelementptr i8, i8* %getch.i596, i64 %316
  %scevgep42524253 = bitcast i8* %scevgep4252 to float*
  %317 = load float, float* %scevgep42524253, align 4
  %neg53 = fsub reassoc ninf nsz float %317, %308
  %scevgep4256 = getelementptr float, float* %scevgep42524253, i64 8192
  %318 = load float, float* %scevgep4256, align 4
  %319 = fmul reassoc ninf nsz float %318, %44
  %320 = fadd reassoc ninf nsz float %319, %288
  %321 = fdiv reassoc ninf nsz float %neg53, %320
  %322 = fdiv reassoc ninf nsz float %321, %308
  %323 = fmul reassoc ninf nsz float %322, %302
  %324 = fmul reassoc ninf nsz float %323, %282
  %325 = fadd reassoc ninf nsz float %324, %292
  store float %325, float* %291, align 4
  %326 = load float, float* %295, align 4
  %327 = insertelement <2 x float> poison, float %322, i64 0
  %328 = shufflevector <2 x float> %327, <2 x float> poison, <2 x i32> zeroinitializer
  %329 = fmul reassoc ninf nsz <2 x float> %328, %301
  %330 = insertelement <2 x float> poison, float %282, i64 0
  %331 = shufflevector <2 x float> %330, <2 x float> poison, <2 x i32> zeroinitializer
  %332 = fmul reassoc ninf nsz <2 x float> %329, %331
  %333 = fadd reassoc ninf nsz <2 x float> %332, %298
  store <2 x float> %333, <2 x float>* %297, align 4
  %334 = load float, float* %286, align 4
  %335 = load <2 x float>, <2 x float>* %299, align 4
  %336 = insertelement <2 x float> poison, float %334, i64 0
  %337 = shufflevector <2 x float> %336, <2 x float> poison, <2 x i32> zeroinitializer
  %338 = fmul reassoc ninf nsz <2 x float> %329, %337
  %339 = fsub reassoc ninf nsz <2 x float> %335, %338
  %340 = fmul reassoc ninf nsz float %323, %334
  %341 = fsub reassoc ninf nsz float %326, %340
  store <2 x float> %339, <2 x float>* %299, align 4
  store float %341, float* %295, align 4
  br label %after_if52

after_if52:                                       ; preds = %for_loop_body43, %true_block50
  %indvars.iv.next3766 = add nsw i64 %indvars.iv3765, 1
  %exitcond3769.not = icmp eq i64 %wide.trip.count3768, %indvars.iv.next3766
  br i1 %exitcond3769.not, label %after_for45.loopexit, label %for_loop_body43

for_loop_body57:                                  ; preds = %for_loop_body57.lr.ph, %after_if66
  %indvars.iv3760 = phi i64 [ %315, %for_loop_body57.lr.ph ], [ %indvars.iv.next3761, %after_if66 ]
  %342 = shl i64 %indvars.iv3760, 3
  %scevgep4238 = getelementptr i8, i8* %getch.i587, i64 %342
  %scevgep42384239 = bitcast i8* %scevgep4238 to i32*
  %scevgep4240 = getelementptr i32, i32* %scevgep42384239, i64 -16384
  %343 = load i32, i32* %scevgep4240, align 4
  %scevgep4237 = getelementptr i32, i32* %scevgep42384239, i64 -16383
  %344 = load i32, i32* %scevgep4237, align 4
  %345 = sext i32 %343 to i64
  %346 = shl nsw i64 %345, 2
  %347 = getelementptr inbounds i8, i8* %getch.i592, i64 %346
  %348 = bitcast i8* %347 to float*
  %349 = load float, float* %348, align 4
  %350 = sext i32 %344 to i64
  %351 = shl nsw i64 %350, 2
  %352 = getelementptr inbounds i8, i8* %getch.i592, i64 %351
  %353 = bitcast i8* %352 to float*
  %354 = load float, float* %353, align 4
  %355 = fadd reassoc ninf nsz float %354, %349
  %356 = mul nsw i64 %345, 12
  %357 = getelementptr inbounds i8, i8* %48, i64 %356
  %getch.i590 = getelementptr i8, i8* %357, i64 8
  %358 = bitcast i8* %getch.i590 to float*
  %359 = load float, float* %358, align 4
  %360 = mul nsw i64 %350, 12
  %361 = getelementptr inbounds i8, i8* %48, i64 %360
  %getch.i588 = getelementptr i8, i8* %361, i64 8
  %362 = bitcast i8* %getch.i588 to float*
  %363 = load float, float* %362, align 4
  %364 = bitcast i8* %357 to <2 x float>*
  %365 = load <2 x float>, <2 x float>* %364, align 4
  %366 = bitcast i8* %361 to <2 x float>*
  %367 = load <2 x float>, <2 x float>* %366, align 4
  %368 = fsub reassoc ninf nsz <2 x float> %365, %367
  %369 = fsub reassoc ninf nsz float %359, %363
  %370 = fmul reassoc ninf nsz <2 x float> %368, %368
  %371 = fmul reassoc ninf nsz float %369, %369
  %shift3794 = shufflevector <2 x float> %370, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %372 = fadd reassoc ninf nsz <2 x float> %shift3794, %370
  %373 = extractelement <2 x float> %372, i64 0
  %374 = fadd reassoc ninf nsz float %373, %371
  %375 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %374)
  %376 = fcmp reassoc ninf nsz ogt float %355, 0.000000e+00
  %377 = fcmp reassoc ninf nsz ogt float %375, 0x3E112E0BE0000000
  %.0211 = select i1 %376, i1 %377, i1 false
  br i1 %.0211, label %true_block64, label %after_if66

after_for59.loopexit:                             ; preds = %after_if66
  br label %after_for59

after_for59:                                      ; preds = %after_for59.loopexit, %after_for45
  %378 = getelementptr i8, i8* %48, i64 208920
  %379 = bitcast i8* %378 to i32*
  %380 = load i32, i32* %379, align 4
  %381 = icmp slt i32 %313, %380
  br i1 %381, label %for_loop_body71.lr.ph, label %after_for73

for_loop_body71.lr.ph:                            ; preds = %after_for59
  %getch.i583 = getelementptr i8, i8* %48, i64 40960
  %getch.i578 = getelementptr i8, i8* %48, i64 143360
  %382 = sext i32 %313 to i64
  %wide.trip.count3758 = sext i32 %380 to i64
  br label %for_loop_body71

true_block64:                                     ; preds = %for_loop_body57
  %383 = shl i64 %indvars.iv3760, 2
  %scevgep4241 = getelementptr i8, i8* %getch.i587, i64 %383
  %scevgep42414242 = bitcast i8* %scevgep4241 to float*
  %384 = load float, float* %scevgep42414242, align 4
  %neg67 = fsub reassoc ninf nsz float %384, %375
  %scevgep4245 = getelementptr float, float* %scevgep42414242, i64 8192
  %385 = load float, float* %scevgep4245, align 4
  %386 = fmul reassoc ninf nsz float %385, %44
  %387 = fadd reassoc ninf nsz float %386, %355
  %388 = fdiv reassoc ninf nsz float %neg67, %387
  %389 = fdiv reassoc ninf nsz float %388, %375
  %390 = fmul reassoc ninf nsz float %389, %369
  %391 = fmul reassoc ninf nsz float %390, %349
  %392 = fadd reassoc ninf nsz float %391, %359
  store float %392, float* %358, align 4
  %393 = load float, float* %362, align 4
  %394 = insertelement <2 x float> poison, float %389, i64 0
  %395 = shufflevector <2 x float> %394, <2 x float> poison, <2 x i32> zeroinitializer
  %396 = fmul reassoc ninf nsz <2 x float> %395, %368
  %397 = insertelement <2 x float> poison, float %349, i64 0
  %398 = shufflevector <2 x float> %397, <2 x float> poison, <2 x i32> zeroinitializer
  %399 = fmul reassoc ninf nsz <2 x float> %396, %398
  %400 = fadd reassoc ninf nsz <2 x float> %399, %365
  store <2 x float> %400, <2 x float>* %364, align 4
  %401 = load float, float* %353, align 4
  %402 = load <2 x float>, <2 x float>* %366, align 4
  %403 = insertelement <2 x float> poison, float %401, i64 0
  %404 = shufflevector <2 x float> %403, <2 x float> poison, <2 x i32> zeroinitializer
  %405 = fmul reassoc ninf nsz <2 x float> %396, %404
  %406 = fsub reassoc ninf nsz <2 x float> %402, %405
  %407 = fmul reassoc ninf nsz float %390, %401
  %408 = fsub reassoc ninf nsz float %393, %407
  store <2 x float> %406, <2 x float>* %366, align 4
  store float %408, float* %362, align 4
  br label %after_if66

after_if66:                                       ; preds = %for_loop_body57, %true_block64
  %indvars.iv.next3761 = add nsw i64 %indvars.iv3760, 1
  %exitcond3764.not = icmp eq i64 %wide.trip.count3763, %indvars.iv.next3761
  br i1 %exitcond3764.not, label %after_for59.loopexit, label %for_loop_body57

for_loop_body71:                                  ; preds = %for_loop_body71.lr.ph, %after_if80
  %indvars.iv3755 = phi i64 [ %382, %for_loop_body71.lr.ph ], [ %indvars.iv.next3756, %after_if80 ]
  %409 = shl i64 %indvars.iv3755, 3
  %scevgep4227 = getelementptr i8, i8* %getch.i578, i64 %409
  %scevgep42274228 = bitcast i8* %scevgep4227 to i32*
  %scevgep4229 = getelementptr i32, i32* %scevgep42274228, i64 -16384
  %410 = load i32, i32* %scevgep4229, align 4
  %scevgep4226 = getelementptr i32, i32* %scevgep42274228, i64 -16383
  %411 = load i32, i32* %scevgep4226, align 4
  %412 = sext i32 %410 to i64
  %413 = shl nsw i64 %412, 2
  %414 = getelementptr inbounds i8, i8* %getch.i583, i64 %413
  %415 = bitcast i8* %414 to float*
  %416 = load float, float* %415, align 4
  %417 = sext i32 %411 to i64
  %418 = shl nsw i64 %417, 2
  %419 = getelementptr inbounds i8, i8* %getch.i583, i64 %418
  %420 = bitcast i8* %419 to float*
  %421 = load float, float* %420, align 4
  %422 = fadd reassoc ninf nsz float %421, %416
  %423 = mul nsw i64 %412, 12
  %424 = getelementptr inbounds i8, i8* %48, i64 %423
  %getch.i581 = getelementptr i8, i8* %424, i64 8
  %425 = bitcast i8* %getch.i581 to float*
  %426 = load float, float* %425, align 4
  %427 = mul nsw i64 %417, 12
  %428 = getelementptr inbounds i8, i8* %48, i64 %427
  %getch.i579 = getelementptr i8, i8* %428, i64 8
  %429 = bitcast i8* %getch.i579 to float*
  %430 = load float, float* %429, align 4
  %431 = bitcast i8* %424 to <2 x float>*
  %432 = load <2 x float>, <2 x float>* %431, align 4
  %433 = bitcast i8* %428 to <2 x float>*
  %434 = load <2 x float>, <2 x float>* %433, align 4
  %435 = fsub reassoc ninf nsz <2 x float> %432, %434
  %436 = fsub reassoc ninf nsz float %426, %430
  %437 = fmul reassoc ninf nsz <2 x float> %435, %435
  %438 = fmul reassoc ninf nsz float %436, %436
  %shift3795 = shufflevector <2 x float> %437, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %439 = fadd reassoc ninf nsz <2 x float> %shift3795, %437
  %440 = extractelement <2 x float> %439, i64 0
  %441 = fadd reassoc ninf nsz float %440, %438
  %442 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %441)
  %443 = fcmp reassoc ninf nsz ogt float %422, 0.000000e+00
  %444 = fcmp reassoc ninf nsz ogt float %442, 0x3E112E0BE0000000
  %.0209 = select i1 %443, i1 %444, i1 false
  br i1 %.0209, label %true_block78, label %after_if80

after_for73.loopexit:                             ; preds = %after_if80
  br label %after_for73

after_for73:                                      ; preds = %after_for73.loopexit, %after_for59
  %445 = getelementptr i8, i8* %48, i64 208924
  %446 = bitcast i8* %445 to i32*
  %447 = load i32, i32* %446, align 4
  %448 = icmp slt i32 %380, %447
  br i1 %448, label %for_loop_body85.lr.ph, label %after_for87

for_loop_body85.lr.ph:                            ; preds = %after_for73
  %getch.i574 = getelementptr i8, i8* %48, i64 40960
  %getch.i569 = getelementptr i8, i8* %48, i64 143360
  %449 = sext i32 %380 to i64
  %wide.trip.count3753 = sext i32 %447 to i64
  br label %for_loop_body85

true_block78:                                     ; preds = %for_loop_body71
  %450 = shl i64 %indvars.iv3755, 2
  %scevgep4230 = getelementptr i8, i8* %getch.i578, i64 %450
  %scevgep42304231 = bitcast i8* %scevgep4230 to float*
  %451 = load float, float* %scevgep42304231, align 4
  %neg81 = fsub reassoc ninf nsz float %451, %442
  %scevgep4234 = getelementptr float, float* %scevgep42304231, i64 8192
  %452 = load float, float* %scevgep4234, align 4
  %453 = fmul reassoc ninf nsz float %452, %44
  %454 = fadd reassoc ninf nsz float %453, %422
  %455 = fdiv reassoc ninf nsz float %neg81, %454
  %456 = fdiv reassoc ninf nsz float %455, %442
  %457 = fmul reassoc ninf nsz float %456, %436
  %458 = fmul reassoc ninf nsz float %457, %416
  %459 = fadd reassoc ninf nsz float %458, %426
  store float %459, float* %425, align 4
  %460 = load float, float* %429, align 4
  %461 = insertelement <2 x float> poison, float %456, i64 0
  %462 = shufflevector <2 x float> %461, <2 x float> poison, <2 x i32> zeroinitializer
  %463 = fmul reassoc ninf nsz <2 x float> %462, %435
  %464 = insertelement <2 x float> poison, float %416, i64 0
  %465 = shufflevector <2 x float> %464, <2 x float> poison, <2 x i32> zeroinitializer
  %466 = fmul reassoc ninf nsz <2 x float> %463, %465
  %467 = fadd reassoc ninf nsz <2 x float> %466, %432
  store <2 x float> %467, <2 x float>* %431, align 4
  %468 = load float, float* %420, align 4
  %469 = load <2 x float>, <2 x float>* %433, align 4
  %470 = insertelement <2 x float> poison, float %468, i64 0
  %471 = shufflevector <2 x float> %470, <2 x float> poison, <2 x i32> zeroinitializer
  %472 = fmul reassoc ninf nsz <2 x float> %463, %471
  %473 = fsub reassoc ninf nsz <2 x float> %469, %472
  %474 = fmul reassoc ninf nsz float %457, %468
  %475 = fsub reassoc ninf nsz float %460, %474
  store <2 x float> %473, <2 x float>* %433, align 4
  store float %475, float* %429, align 4
  br label %after_if80

after_if80:                                       ; preds = %for_loop_body71, %true_block78
  %indvars.iv.next3756 = add nsw i64 %indvars.iv3755, 1
  %exitcond3759.not = icmp eq i64 %wide.trip.count3758, %indvars.iv.next3756
  br i1 %exitcond3759.not, label %after_for73.loopexit, label %for_loop_body71

for_loop_body85:                                  ; preds = %for_loop_body85.lr.ph, %after_if94
  %indvars.iv3750 = phi i64 [ %449, %for_loop_body85.lr.ph ], [ %indvars.iv.next3751, %after_if94 ]
  %476 = shl i64 %indvars.iv3750, 3
  %scevgep4216 = getelementptr i8, i8* %getch.i569, i64 %476
  %scevgep42164217 = bitcast i8* %scevgep4216 to i32*
  %scevgep4218 = getelementptr i32, i32* %scevgep42164217, i64 -16384
  %477 = load i32, i32* %scevgep4218, align 4
  %scevgep4215 = getelementptr i32, i32* %scevgep42164217, i64 -16383
  %478 = load i32, i32* %scevgep4215, align 4
  %479 = sext i32 %477 to i64
  %480 = shl nsw i64 %479, 2
  %481 = getelementptr inbounds i8, i8* %getch.i574, i64 %480
  %482 = bitcast i8* %481 to float*
  %483 = load float, float* %482, align 4
  %484 = sext i32 %478 to i64
  %485 = shl nsw i64 %484, 2
  %486 = getelementptr inbounds i8, i8* %getch.i574, i64 %485
  %487 = bitcast i8* %486 to float*
  %488 = load float, float* %487, align 4
  %489 = fadd reassoc ninf nsz float %488, %483
  %490 = mul nsw i64 %479, 12
  %491 = getelementptr inbounds i8, i8* %48, i64 %490
  %getch.i572 = getelementptr i8, i8* %491, i64 8
  %492 = bitcast i8* %getch.i572 to float*
  %493 = load float, float* %492, align 4
  %494 = mul nsw i64 %484, 12
  %495 = getelementptr inbounds i8, i8* %48, i64 %494
  %getch.i570 = getelementptr i8, i8* %495, i64 8
  %496 = bitcast i8* %getch.i570 to float*
  %497 = load float, float* %496, align 4
  %498 = bitcast i8* %491 to <2 x float>*
  %499 = load <2 x float>, <2 x float>* %498, align 4
  %500 = bitcast i8* %495 to <2 x float>*
  %501 = load <2 x float>, <2 x float>* %500, align 4
  %502 = fsub reassoc ninf nsz <2 x float> %499, %501
  %503 = fsub reassoc ninf nsz float %493, %497
  %504 = fmul reassoc ninf nsz <2 x float> %502, %502
  %505 = fmul reassoc ninf nsz float %503, %503
  %shift3796 = shufflevector <2 x float> %504, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %506 = fadd reassoc ninf nsz <2 x float> %shift3796, %504
  %507 = extractelement <2 x float> %506, i64 0
  %508 = fadd reassoc ninf nsz float %507, %505
  %509 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %508)
  %510 = fcmp reassoc ninf nsz ogt float %489, 0.000000e+00
  %511 = fcmp reassoc ninf nsz ogt float %509, 0x3E112E0BE0000000
  %.0207 = select i1 %510, i1 %511, i1 false
  br i1 %.0207, label %true_block92, label %after_if94

after_for87.loopexit:                             ; preds = %after_if94
  br label %after_for87

after_for87:                                      ; preds = %after_for87.loopexit, %after_for73
  %512 = getelementptr i8, i8* %48, i64 208928
  %513 = bitcast i8* %512 to i32*
  %514 = load i32, i32* %513, align 4
  %515 = icmp slt i32 %447, %514
  br i1 %515, label %for_loop_body99.lr.ph, label %after_for101

for_loop_body99.lr.ph:                            ; preds = %after_for87
  %getch.i565 = getelementptr i8, i8* %48, i64 40960
  %getch.i560 = getelementptr i8, i8* %48, i64 143360
  %516 = sext i32 %447 to i64
  %wide.trip.count3748 = sext i32 %514 to i64
  br label %for_loop_body99

true_block92:                                     ; preds = %for_loop_body85
  %517 = shl i64 %indvars.iv3750, 2
  %scevgep4219 = getelementptr i8, i8* %getch.i569, i64 %517
  %scevgep42194220 = bitcast i8* %scevgep4219 to float*
  %518 = load float, float* %scevgep42194220, align 4
  %neg95 = fsub reassoc ninf nsz float %518, %509
  %scevgep4223 = getelementptr float, float* %scevgep42194220, i64 8192
  %519 = load float, float* %scevgep4223, align 4
  %520 = fmul reassoc ninf nsz float %519, %44
  %521 = fadd reassoc ninf nsz float %520, %489
  %522 = fdiv reassoc ninf nsz float %neg95, %521
  %523 = fdiv reassoc ninf nsz float %522, %509
  %524 = fmul reassoc ninf nsz float %523, %503
  %525 = fmul reassoc ninf nsz float %524, %483
  %526 = fadd reassoc ninf nsz float %525, %493
  store float %526, float* %492, align 4
  %527 = load float, float* %496, align 4
  %528 = insertelement <2 x float> poison, float %523, i64 0
  %529 = shufflevector <2 x float> %528, <2 x float> poison, <2 x i32> zeroinitializer
  %530 = fmul reassoc ninf nsz <2 x float> %529, %502
  %531 = insertelement <2 x float> poison, float %483, i64 0
  %532 = shufflevector <2 x float> %531, <2 x float> poison, <2 x i32> zeroinitializer
  %533 = fmul reassoc ninf nsz <2 x float> %530, %532
  %534 = fadd reassoc ninf nsz <2 x float> %533, %499
  store <2 x float> %534, <2 x float>* %498, align 4
  %535 = load float, float* %487, align 4
  %536 = load <2 x float>, <2 x float>* %500, align 4
  %537 = insertelement <2 x float> poison, float %535, i64 0
  %538 = shufflevector <2 x float> %537, <2 x float> poison, <2 x i32> zeroinitializer
  %539 = fmul reassoc ninf nsz <2 x float> %530, %538
  %540 = fsub reassoc ninf nsz <2 x float> %536, %539
  %541 = fmul reassoc ninf nsz float %524, %535
  %542 = fsub reassoc ninf nsz float %527, %541
  store <2 x float> %540, <2 x float>* %500, align 4
  store float %542, float* %496, align 4
  br label %after_if94

after_if94:                                       ; preds = %for_loop_body85, %true_block92
  %indvars.iv.next3751 = add nsw i64 %indvars.iv3750, 1
  %exitcond3754.not = icmp eq i64 %wide.trip.count3753, %indvars.iv.next3751
  br i1 %exitcond3754.not, label %after_for87.loopexit, label %for_loop_body85

for_loop_body99:                                  ; preds = %for_loop_body99.lr.ph, %after_if108
  %indvars.iv3745 = phi i64 [ %516, %for_loop_body99.lr.ph ], [ %indvars.iv.next3746, %after_if108 ]
  %543 = shl i64 %indvars.iv3745, 3
  %scevgep4205 = getelementptr i8, i8* %getch.i560, i64 %543
  %scevgep42054206 = bitcast i8* %scevgep4205 to i32*
  %scevgep4207 = getelementptr i32, i32* %scevgep42054206, i64 -16384
  %544 = load i32, i32* %scevgep4207, align 4
  %scevgep4204 = getelementptr i32, i32* %scevgep42054206, i64 -16383
  %545 = load i32, i32* %scevgep4204, align 4
  %546 = sext i32 %544 to i64
  %547 = shl nsw i64 %546, 2
  %548 = getelementptr inbounds i8, i8* %getch.i565, i64 %547
  %549 = bitcast i8* %548 to float*
  %550 = load float, float* %549, align 4
  %551 = sext i32 %545 to i64
  %552 = shl nsw i64 %551, 2
  %553 = getelementptr inbounds i8, i8* %getch.i565, i64 %552
  %554 = bitcast i8* %553 to float*
  %555 = load float, float* %554, align 4
  %556 = fadd reassoc ninf nsz float %555, %550
  %557 = mul nsw i64 %546, 12
  %558 = getelementptr inbounds i8, i8* %48, i64 %557
  %getch.i563 = getelementptr i8, i8* %558, i64 8
  %559 = bitcast i8* %getch.i563 to float*
  %560 = load float, float* %559, align 4
  %561 = mul nsw i64 %551, 12
  %562 = getelementptr inbounds i8, i8* %48, i64 %561
  %getch.i561 = getelementptr i8, i8* %562, i64 8
  %563 = bitcast i8* %getch.i561 to float*
  %564 = load float, float* %563, align 4
  %565 = bitcast i8* %558 to <2 x float>*
  %566 = load <2 x float>, <2 x float>* %565, align 4
  %567 = bitcast i8* %562 to <2 x float>*
  %568 = load <2 x float>, <2 x float>* %567, align 4
  %569 = fsub reassoc ninf nsz <2 x float> %566, %568
  %570 = fsub reassoc ninf nsz float %560, %564
  %571 = fmul reassoc ninf nsz <2 x float> %569, %569
  %572 = fmul reassoc ninf nsz float %570, %570
  %shift3797 = shufflevector <2 x float> %571, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %573 = fadd reassoc ninf nsz <2 x float> %shift3797, %571
  %574 = extractelement <2 x float> %573, i64 0
  %575 = fadd reassoc ninf nsz float %574, %572
  %576 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %575)
  %577 = fcmp reassoc ninf nsz ogt float %556, 0.000000e+00
  %578 = fcmp reassoc ninf nsz ogt float %576, 0x3E112E0BE0000000
  %.0205 = select i1 %577, i1 %578, i1 false
  br i1 %.0205, label %true_block106, label %after_if108

after_for101.loopexit:                            ; preds = %after_if108
  br label %after_for101

after_for101:                                     ; preds = %after_for101.loopexit, %after_for87
  %579 = getelementptr i8, i8* %48, i64 208932
  %580 = bitcast i8* %579 to i32*
  %581 = load i32, i32* %580, align 4
  %582 = icmp slt i32 %514, %581
  br i1 %582, label %for_loop_body113.lr.ph, label %after_for115

for_loop_body113.lr.ph:                           ; preds = %after_for101
  %getch.i556 = getelementptr i8, i8* %48, i64 40960
  %getch.i551 = getelementptr i8, i8* %48, i64 143360
  %583 = sext i32 %514 to i64
  %wide.trip.count3743 = sext i32 %581 to i64
  br label %for_loop_body113

true_block106:                                    ; preds = %for_loop_body99
  %584 = shl i64 %indvars.iv3745, 2
  %scevgep4208 = getelementptr i8, i8* %getch.i560, i64 %584
  %scevgep42084209 = bitcast i8* %scevgep4208 to float*
  %585 = load float, float* %scevgep42084209, align 4
  %neg109 = fsub reassoc ninf nsz float %585, %576
  %scevgep4212 = getelementptr float, float* %scevgep42084209, i64 8192
  %586 = load float, float* %scevgep4212, align 4
  %587 = fmul reassoc ninf nsz float %586, %44
  %588 = fadd reassoc ninf nsz float %587, %556
  %589 = fdiv reassoc ninf nsz float %neg109, %588
  %590 = fdiv reassoc ninf nsz float %589, %576
  %591 = fmul reassoc ninf nsz float %590, %570
  %592 = fmul reassoc ninf nsz float %591, %550
  %593 = fadd reassoc ninf nsz float %592, %560
  store float %593, float* %559, align 4
  %594 = load float, float* %563, align 4
  %595 = insertelement <2 x float> poison, float %590, i64 0
  %596 = shufflevector <2 x float> %595, <2 x float> poison, <2 x i32> zeroinitializer
  %597 = fmul reassoc ninf nsz <2 x float> %596, %569
  %598 = insertelement <2 x float> poison, float %550, i64 0
  %599 = shufflevector <2 x float> %598, <2 x float> poison, <2 x i32> zeroinitializer
  %600 = fmul reassoc ninf nsz <2 x float> %597, %599
  %601 = fadd reassoc ninf nsz <2 x float> %600, %566
  store <2 x float> %601, <2 x float>* %565, align 4
  %602 = load float, float* %554, align 4
  %603 = load <2 x float>, <2 x float>* %567, align 4
  %604 = insertelement <2 x float> poison, float %602, i64 0
  %605 = shufflevector <2 x float> %604, <2 x float> poison, <2 x i32> zeroinitializer
  %606 = fmul reassoc ninf nsz <2 x float> %597, %605
  %607 = fsub reassoc ninf nsz <2 x float> %603, %606
  %608 = fmul reassoc ninf nsz float %591, %602
  %609 = fsub reassoc ninf nsz float %594, %608
  store <2 x float> %607, <2 x float>* %567, align 4
  store float %609, float* %563, align 4
  br label %after_if108

after_if108:                                      ; preds = %for_loop_body99, %true_block106
  %indvars.iv.next3746 = add nsw i64 %indvars.iv3745, 1
  %exitcond3749.not = icmp eq i64 %wide.trip.count3748, %indvars.iv.next3746
  br i1 %exitcond3749.not, label %after_for101.loopexit, label %for_loop_body99

for_loop_body113:                                 ; preds = %for_loop_body113.lr.ph, %after_if122
  %indvars.iv3740 = phi i64 [ %583, %for_loop_body113.lr.ph ], [ %indvars.iv.next3741, %after_if122 ]
  %610 = shl i64 %indvars.iv3740, 3
  %scevgep4194 = getelementptr i8, i8* %getch.i551, i64 %610
  %scevgep41944195 = bitcast i8* %scevgep4194 to i32*
  %scevgep4196 = getelementptr i32, i32* %scevgep41944195, i64 -16384
  %611 = load i32, i32* %scevgep4196, align 4
  %scevgep4193 = getelementptr i32, i32* %scevgep41944195, i64 -16383
  %612 = load i32, i32* %scevgep4193, align 4
  %613 = sext i32 %611 to i64
  %614 = shl nsw i64 %613, 2
  %615 = getelementptr inbounds i8, i8* %getch.i556, i64 %614
  %616 = bitcast i8* %615 to float*
  %617 = load float, float* %616, align 4
  %618 = sext i32 %612 to i64
  %619 = shl nsw i64 %618, 2
  %620 = getelementptr inbounds i8, i8* %getch.i556, i64 %619
  %621 = bitcast i8* %620 to float*
  %622 = load float, float* %621, align 4
  %623 = fadd reassoc ninf nsz float %622, %617
  %624 = mul nsw i64 %613, 12
  %625 = getelementptr inbounds i8, i8* %48, i64 %624
  %getch.i554 = getelementptr i8, i8* %625, i64 8
  %626 = bitcast i8* %getch.i554 to float*
  %627 = load float, float* %626, align 4
  %628 = mul nsw i64 %618, 12
  %629 = getelementptr inbounds i8, i8* %48, i64 %628
  %getch.i552 = getelementptr i8, i8* %629, i64 8
  %630 = bitcast i8* %getch.i552 to float*
  %631 = load float, float* %630, align 4
  %632 = bitcast i8* %625 to <2 x float>*
  %633 = load <2 x float>, <2 x float>* %632, align 4
  %634 = bitcast i8* %629 to <2 x float>*
  %635 = load <2 x float>, <2 x float>* %634, align 4
  %636 = fsub reassoc ninf nsz <2 x float> %633, %635
  %637 = fsub reassoc ninf nsz float %627, %631
  %638 = fmul reassoc ninf nsz <2 x float> %636, %636
  %639 = fmul reassoc ninf nsz float %637, %637
  %shift3798 = shufflevector <2 x float> %638, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %640 = fadd reassoc ninf nsz <2 x float> %shift3798, %638
  %641 = extractelement <2 x float> %640, i64 0
  %642 = fadd reassoc ninf nsz float %641, %639
  %643 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %642)
  %644 = fcmp reassoc ninf nsz ogt float %623, 0.000000e+00
  %645 = fcmp reassoc ninf nsz ogt float %643, 0x3E112E0BE0000000
  %.0203 = select i1 %644, i1 %645, i1 false
  br i1 %.0203, label %true_block120, label %after_if122

after_for115.loopexit:                            ; preds = %after_if122
  br label %after_for115

after_for115:                                     ; preds = %after_for115.loopexit, %after_for101
  %646 = getelementptr i8, i8* %48, i64 208936
  %647 = bitcast i8* %646 to i32*
  %648 = load i32, i32* %647, align 4
  %649 = icmp slt i32 %581, %648
  br i1 %649, label %for_loop_body127.lr.ph, label %after_for129

for_loop_body127.lr.ph:                           ; preds = %after_for115
  %getch.i547 = getelementptr i8, i8* %48, i64 40960
  %getch.i542 = getelementptr i8, i8* %48, i64 143360
  %650 = sext i32 %581 to i64
  %wide.trip.count3738 = sext i32 %648 to i64
  br label %for_loop_body127

true_block120:                                    ; preds = %for_loop_body113
  %651 = shl i64 %indvars.iv3740, 2
  %scevgep4197 = getelementptr i8, i8* %getch.i551, i64 %651
  %scevgep41974198 = bitcast i8* %scevgep4197 to float*
  %652 = load float, float* %scevgep41974198, align 4
  %neg123 = fsub reassoc ninf nsz float %652, %643
  %scevgep4201 = getelementptr float, float* %scevgep41974198, i64 8192
  %653 = load float, float* %scevgep4201, align 4
  %654 = fmul reassoc ninf nsz float %653, %44
  %655 = fadd reassoc ninf nsz float %654, %623
  %656 = fdiv reassoc ninf nsz float %neg123, %655
  %657 = fdiv reassoc ninf nsz float %656, %643
  %658 = fmul reassoc ninf nsz float %657, %637
  %659 = fmul reassoc ninf nsz float %658, %617
  %660 = fadd reassoc ninf nsz float %659, %627
  store float %660, float* %626, align 4
  %661 = load float, float* %630, align 4
  %662 = insertelement <2 x float> poison, float %657, i64 0
  %663 = shufflevector <2 x float> %662, <2 x float> poison, <2 x i32> zeroinitializer
  %664 = fmul reassoc ninf nsz <2 x float> %663, %636
  %665 = insertelement <2 x float> poison, float %617, i64 0
  %666 = shufflevector <2 x float> %665, <2 x float> poison, <2 x i32> zeroinitializer
  %667 = fmul reassoc ninf nsz <2 x float> %664, %666
  %668 = fadd reassoc ninf nsz <2 x float> %667, %633
  store <2 x float> %668, <2 x float>* %632, align 4
  %669 = load float, float* %621, align 4
  %670 = load <2 x float>, <2 x float>* %634, align 4
  %671 = insertelement <2 x float> poison, float %669, i64 0
  %672 = shufflevector <2 x float> %671, <2 x float> poison, <2 x i32> zeroinitializer
  %673 = fmul reassoc ninf nsz <2 x float> %664, %672
  %674 = fsub reassoc ninf nsz <2 x float> %670, %673
  %675 = fmul reassoc ninf nsz float %658, %669
  %676 = fsub reassoc ninf nsz float %661, %675
  store <2 x float> %674, <2 x float>* %634, align 4
  store float %676, float* %630, align 4
  br label %after_if122

after_if122:                                      ; preds = %for_loop_body113, %true_block120
  %indvars.iv.next3741 = add nsw i64 %indvars.iv3740, 1
  %exitcond3744.not = icmp eq i64 %wide.trip.count3743, %indvars.iv.next3741
  br i1 %exitcond3744.not, label %after_for115.loopexit, label %for_loop_body113

for_loop_body127:                                 ; preds = %for_loop_body127.lr.ph, %after_if136
  %indvars.iv3735 = phi i64 [ %650, %for_loop_body127.lr.ph ], [ %indvars.iv.next3736, %after_if136 ]
  %677 = shl i64 %indvars.iv3735, 3
  %scevgep4183 = getelementptr i8, i8* %getch.i542, i64 %677
  %scevgep41834184 = bitcast i8* %scevgep4183 to i32*
  %scevgep4185 = getelementptr i32, i32* %scevgep41834184, i64 -16384
  %678 = load i32, i32* %scevgep4185, align 4
  %scevgep4182 = getelementptr i32, i32* %scevgep41834184, i64 -16383
  %679 = load i32, i32* %scevgep4182, align 4
  %680 = sext i32 %678 to i64
  %681 = shl nsw i64 %680, 2
  %682 = getelementptr inbounds i8, i8* %getch.i547, i64 %681
  %683 = bitcast i8* %682 to float*
  %684 = load float, float* %683, align 4
  %685 = sext i32 %679 to i64
  %686 = shl nsw i64 %685, 2
  %687 = getelementptr inbounds i8, i8* %getch.i547, i64 %686
  %688 = bitcast i8* %687 to float*
  %689 = load float, float* %688, align 4
  %690 = fadd reassoc ninf nsz float %689, %684
  %691 = mul nsw i64 %680, 12
  %692 = getelementptr inbounds i8, i8* %48, i64 %691
  %getch.i545 = getelementptr i8, i8* %692, i64 8
  %693 = bitcast i8* %getch.i545 to float*
  %694 = load float, float* %693, align 4
  %695 = mul nsw i64 %685, 12
  %696 = getelementptr inbounds i8, i8* %48, i64 %695
  %getch.i543 = getelementptr i8, i8* %696, i64 8
  %697 = bitcast i8* %getch.i543 to float*
  %698 = load float, float* %697, align 4
  %699 = bitcast i8* %692 to <2 x float>*
  %700 = load <2 x float>, <2 x float>* %699, align 4
  %701 = bitcast i8* %696 to <2 x float>*
  %702 = load <2 x float>, <2 x float>* %701, align 4
  %703 = fsub reassoc ninf nsz <2 x float> %700, %702
  %704 = fsub reassoc ninf nsz float %694, %698
  %705 = fmul reassoc ninf nsz <2 x float> %703, %703
  %706 = fmul reassoc ninf nsz float %704, %704
  %shift3799 = shufflevector <2 x float> %705, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %707 = fadd reassoc ninf nsz <2 x float> %shift3799, %705
  %708 = extractelement <2 x float> %707, i64 0
  %709 = fadd reassoc ninf nsz float %708, %706
  %710 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %709)
  %711 = fcmp reassoc ninf nsz ogt float %690, 0.000000e+00
  %712 = fcmp reassoc ninf nsz ogt float %710, 0x3E112E0BE0000000
  %.0201 = select i1 %711, i1 %712, i1 false
  br i1 %.0201, label %true_block134, label %after_if136

after_for129.loopexit:                            ; preds = %after_if136
  br label %after_for129

after_for129:                                     ; preds = %after_for129.loopexit, %after_for115
  %713 = getelementptr i8, i8* %48, i64 208940
  %714 = bitcast i8* %713 to i32*
  %715 = load i32, i32* %714, align 4
  %716 = icmp slt i32 %648, %715
  br i1 %716, label %for_loop_body141.lr.ph, label %after_for143

for_loop_body141.lr.ph:                           ; preds = %after_for129
  %getch.i538 = getelementptr i8, i8* %48, i64 40960
  %getch.i533 = getelementptr i8, i8* %48, i64 143360
  %717 = sext i32 %648 to i64
  %wide.trip.count3733 = sext i32 %715 to i64
  br label %for_loop_body141

true_block134:                                    ; preds = %for_loop_body127
  %718 = shl i64 %indvars.iv3735, 2
  %scevgep4186 = getelementptr i8, i8* %getch.i542, i64 %718
  %scevgep41864187 = bitcast i8* %scevgep4186 to float*
  %719 = load float, float* %scevgep41864187, align 4
  %neg137 = fsub reassoc ninf nsz float %719, %710
  %scevgep4190 = getelementptr float, float* %scevgep41864187, i64 8192
  %720 = load float, float* %scevgep4190, align 4
  %721 = fmul reassoc ninf nsz float %720, %44
  %722 = fadd reassoc ninf nsz float %721, %690
  %723 = fdiv reassoc ninf nsz float %neg137, %722
  %724 = fdiv reassoc ninf nsz float %723, %710
  %725 = fmul reassoc ninf nsz float %724, %704
  %726 = fmul reassoc ninf nsz float %725, %684
  %727 = fadd reassoc ninf nsz float %726, %694
  store float %727, float* %693, align 4
  %728 = load float, float* %697, align 4
  %729 = insertelement <2 x float> poison, float %724, i64 0
  %730 = shufflevector <2 x float> %729, <2 x float> poison, <2 x i32> zeroinitializer
  %731 = fmul reassoc ninf nsz <2 x float> %730, %703
  %732 = insertelement <2 x float> poison, float %684, i64 0
  %733 = shufflevector <2 x float> %732, <2 x float> poison, <2 x i32> zeroinitializer
  %734 = fmul reassoc ninf nsz <2 x float> %731, %733
  %735 = fadd reassoc ninf nsz <2 x float> %734, %700
  store <2 x float> %735, <2 x float>* %699, align 4
  %736 = load float, float* %688, align 4
  %737 = load <2 x float>, <2 x float>* %701, align 4
  %738 = insertelement <2 x float> poison, float %736, i64 0
  %739 = shufflevector <2 x float> %738, <2 x float> poison, <2 x i32> zeroinitializer
  %740 = fmul reassoc ninf nsz <2 x float> %731, %739
  %741 = fsub reassoc ninf nsz <2 x float> %737, %740
  %742 = fmul reassoc ninf nsz float %725, %736
  %743 = fsub reassoc ninf nsz float %728, %742
  store <2 x float> %741, <2 x float>* %701, align 4
  store float %743, float* %697, align 4
  br label %after_if136

after_if136:                                      ; preds = %for_loop_body127, %true_block134
  %indvars.iv.next3736 = add nsw i64 %indvars.iv3735, 1
  %exitcond3739.not = icmp eq i64 %wide.trip.count3738, %indvars.iv.next3736
  br i1 %exitcond3739.not, label %after_for129.loopexit, label %for_loop_body127

for_loop_body141:                                 ; preds = %for_loop_body141.lr.ph, %after_if150
  %indvars.iv3730 = phi i64 [ %717, %for_loop_body141.lr.ph ], [ %indvars.iv.next3731, %after_if150 ]
  %744 = shl i64 %indvars.iv3730, 3
  %scevgep4172 = getelementptr i8, i8* %getch.i533, i64 %744
  %scevgep41724173 = bitcast i8* %scevgep4172 to i32*
  %scevgep4174 = getelementptr i32, i32* %scevgep41724173, i64 -16384
  %745 = load i32, i32* %scevgep4174, align 4
  %scevgep4171 = getelementptr i32, i32* %scevgep41724173, i64 -16383
  %746 = load i32, i32* %scevgep4171, align 4
  %747 = sext i32 %745 to i64
  %748 = shl nsw i64 %747, 2
  %749 = getelementptr inbounds i8, i8* %getch.i538, i64 %748
  %750 = bitcast i8* %749 to float*
  %751 = load float, float* %750, align 4
  %752 = sext i32 %746 to i64
  %753 = shl nsw i64 %752, 2
  %754 = getelementptr inbounds i8, i8* %getch.i538, i64 %753
  %755 = bitcast i8* %754 to float*
  %756 = load float, float* %755, align 4
  %757 = fadd reassoc ninf nsz float %756, %751
  %758 = mul nsw i64 %747, 12
  %759 = getelementptr inbounds i8, i8* %48, i64 %758
  %getch.i536 = getelementptr i8, i8* %759, i64 8
  %760 = bitcast i8* %getch.i536 to float*
  %761 = load float, float* %760, align 4
  %762 = mul nsw i64 %752, 12
  %763 = getelementptr inbounds i8, i8* %48, i64 %762
  %getch.i534 = getelementptr i8, i8* %763, i64 8
  %764 = bitcast i8* %getch.i534 to float*
  %765 = load float, float* %764, align 4
  %766 = bitcast i8* %759 to <2 x float>*
  %767 = load <2 x float>, <2 x float>* %766, align 4
  %768 = bitcast i8* %763 to <2 x float>*
  %769 = load <2 x float>, <2 x float>* %768, align 4
  %770 = fsub reassoc ninf nsz <2 x float> %767, %769
  %771 = fsub reassoc ninf nsz float %761, %765
  %772 = fmul reassoc ninf nsz <2 x float> %770, %770
  %773 = fmul reassoc ninf nsz float %771, %771
  %shift3800 = shufflevector <2 x float> %772, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %774 = fadd reassoc ninf nsz <2 x float> %shift3800, %772
  %775 = extractelement <2 x float> %774, i64 0
  %776 = fadd reassoc ninf nsz float %775, %773
  %777 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %776)
  %778 = fcmp reassoc ninf nsz ogt float %757, 0.000000e+00
  %779 = fcmp reassoc ninf nsz ogt float %777, 0x3E112E0BE0000000
  %.0199 = select i1 %778, i1 %779, i1 false
  br i1 %.0199, label %true_block148, label %after_if150

after_for143.loopexit:                            ; preds = %after_if150
  br label %after_for143

after_for143:                                     ; preds = %after_for143.loopexit, %after_for129
  %780 = getelementptr i8, i8* %48, i64 208944
  %781 = bitcast i8* %780 to i32*
  %782 = load i32, i32* %781, align 4
  %783 = icmp slt i32 %715, %782
  br i1 %783, label %for_loop_body155.lr.ph, label %after_for157

for_loop_body155.lr.ph:                           ; preds = %after_for143
  %getch.i529 = getelementptr i8, i8* %48, i64 40960
  %getch.i524 = getelementptr i8, i8* %48, i64 143360
  %784 = sext i32 %715 to i64
  %wide.trip.count3728 = sext i32 %782 to i64
  br label %for_loop_body155

true_block148:                                    ; preds = %for_loop_body141
  %785 = shl i64 %indvars.iv3730, 2
  %scevgep4175 = getelementptr i8, i8* %getch.i533, i64 %785
  %scevgep41754176 = bitcast i8* %scevgep4175 to float*
  %786 = load float, float* %scevgep41754176, align 4
  %neg151 = fsub reassoc ninf nsz float %786, %777
  %scevgep4179 = getelementptr float, float* %scevgep41754176, i64 8192
  %787 = load float, float* %scevgep4179, align 4
  %788 = fmul reassoc ninf nsz float %787, %44
  %789 = fadd reassoc ninf nsz float %788, %757
  %790 = fdiv reassoc ninf nsz float %neg151, %789
  %791 = fdiv reassoc ninf nsz float %790, %777
  %792 = fmul reassoc ninf nsz float %791, %771
  %793 = fmul reassoc ninf nsz float %792, %751
  %794 = fadd reassoc ninf nsz float %793, %761
  store float %794, float* %760, align 4
  %795 = load float, float* %764, align 4
  %796 = insertelement <2 x float> poison, float %791, i64 0
  %797 = shufflevector <2 x float> %796, <2 x float> poison, <2 x i32> zeroinitializer
  %798 = fmul reassoc ninf nsz <2 x float> %797, %770
  %799 = insertelement <2 x float> poison, float %751, i64 0
  %800 = shufflevector <2 x float> %799, <2 x float> poison, <2 x i32> zeroinitializer
  %801 = fmul reassoc ninf nsz <2 x float> %798, %800
  %802 = fadd reassoc ninf nsz <2 x float> %801, %767
  store <2 x float> %802, <2 x float>* %766, align 4
  %803 = load float, float* %755, align 4
  %804 = load <2 x float>, <2 x float>* %768, align 4
  %805 = insertelement <2 x float> poison, float %803, i64 0
  %806 = shufflevector <2 x float> %805, <2 x float> poison, <2 x i32> zeroinitializer
  %807 = fmul reassoc ninf nsz <2 x float> %798, %806
  %808 = fsub reassoc ninf nsz <2 x float> %804, %807
  %809 = fmul reassoc ninf nsz float %792, %803
  %810 = fsub reassoc ninf nsz float %795, %809
  store <2 x float> %808, <2 x float>* %768, align 4
  store float %810, float* %764, align 4
  br label %after_if150

after_if150:                                      ; preds = %for_loop_body141, %true_block148
  %indvars.iv.next3731 = add nsw i64 %indvars.iv3730, 1
  %exitcond3734.not = icmp eq i64 %wide.trip.count3733, %indvars.iv.next3731
  br i1 %exitcond3734.not, label %after_for143.loopexit, label %for_loop_body141

for_loop_body155:                                 ; preds = %for_loop_body155.lr.ph, %after_if164
  %indvars.iv3725 = phi i64 [ %784, %for_loop_body155.lr.ph ], [ %indvars.iv.next3726, %after_if164 ]
  %811 = shl i64 %indvars.iv3725, 3
  %scevgep4161 = getelementptr i8, i8* %getch.i524, i64 %811
  %scevgep41614162 = bitcast i8* %scevgep4161 to i32*
  %scevgep4163 = getelementptr i32, i32* %scevgep41614162, i64 -16384
  %812 = load i32, i32* %scevgep4163, align 4
  %scevgep4160 = getelementptr i32, i32* %scevgep41614162, i64 -16383
  %813 = load i32, i32* %scevgep4160, align 4
  %814 = sext i32 %812 to i64
  %815 = shl nsw i64 %814, 2
  %816 = getelementptr inbounds i8, i8* %getch.i529, i64 %815
  %817 = bitcast i8* %816 to float*
  %818 = load float, float* %817, align 4
  %819 = sext i32 %813 to i64
  %820 = shl nsw i64 %819, 2
  %821 = getelementptr inbounds i8, i8* %getch.i529, i64 %820
  %822 = bitcast i8* %821 to float*
  %823 = load float, float* %822, align 4
  %824 = fadd reassoc ninf nsz float %823, %818
  %825 = mul nsw i64 %814, 12
  %826 = getelementptr inbounds i8, i8* %48, i64 %825
  %getch.i527 = getelementptr i8, i8* %826, i64 8
  %827 = bitcast i8* %getch.i527 to float*
  %828 = load float, float* %827, align 4
  %829 = mul nsw i64 %819, 12
  %830 = getelementptr inbounds i8, i8* %48, i64 %829
  %getch.i525 = getelementptr i8, i8* %830, i64 8
  %831 = bitcast i8* %getch.i525 to float*
  %832 = load float, float* %831, align 4
  %833 = bitcast i8* %826 to <2 x float>*
  %834 = load <2 x float>, <2 x float>* %833, align 4
  %835 = bitcast i8* %830 to <2 x float>*
  %836 = load <2 x float>, <2 x float>* %835, align 4
  %837 = fsub reassoc ninf nsz <2 x float> %834, %836
  %838 = fsub reassoc ninf nsz float %828, %832
  %839 = fmul reassoc ninf nsz <2 x float> %837, %837
  %840 = fmul reassoc ninf nsz float %838, %838
  %shift3801 = shufflevector <2 x float> %839, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %841 = fadd reassoc ninf nsz <2 x float> %shift3801, %839
  %842 = extractelement <2 x float> %841, i64 0
  %843 = fadd reassoc ninf nsz float %842, %840
  %844 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %843)
  %845 = fcmp reassoc ninf nsz ogt float %824, 0.000000e+00
  %846 = fcmp reassoc ninf nsz ogt float %844, 0x3E112E0BE0000000
  %.0197 = select i1 %845, i1 %846, i1 false
  br i1 %.0197, label %true_block162, label %after_if164

after_for157.loopexit:                            ; preds = %after_if164
  br label %after_for157

after_for157:                                     ; preds = %after_for157.loopexit, %after_for143
  %847 = getelementptr i8, i8* %48, i64 208948
  %848 = bitcast i8* %847 to i32*
  %849 = load i32, i32* %848, align 4
  %850 = icmp slt i32 %782, %849
  br i1 %850, label %for_loop_body169.lr.ph, label %after_for171

for_loop_body169.lr.ph:                           ; preds = %after_for157
  %getch.i520 = getelementptr i8, i8* %48, i64 40960
  %getch.i515 = getelementptr i8, i8* %48, i64 143360
  %851 = sext i32 %782 to i64
  %wide.trip.count3723 = sext i32 %849 to i64
  br label %for_loop_body169

true_block162:                                    ; preds = %for_loop_body155
  %852 = shl i64 %indvars.iv3725, 2
  %scevgep4164 = getelementptr i8, i8* %getch.i524, i64 %852
  %scevgep41644165 = bitcast i8* %scevgep4164 to float*
  %853 = load float, float* %scevgep41644165, align 4
  %neg165 = fsub reassoc ninf nsz float %853, %844
  %scevgep4168 = getelementptr float, float* %scevgep41644165, i64 8192
  %854 = load float, float* %scevgep4168, align 4
  %855 = fmul reassoc ninf nsz float %854, %44
  %856 = fadd reassoc ninf nsz float %855, %824
  %857 = fdiv reassoc ninf nsz float %neg165, %856
  %858 = fdiv reassoc ninf nsz float %857, %844
  %859 = fmul reassoc ninf nsz float %858, %838
  %860 = fmul reassoc ninf nsz float %859, %818
  %861 = fadd reassoc ninf nsz float %860, %828
  store float %861, float* %827, align 4
  %862 = load float, float* %831, align 4
  %863 = insertelement <2 x float> poison, float %858, i64 0
  %864 = shufflevector <2 x float> %863, <2 x float> poison, <2 x i32> zeroinitializer
  %865 = fmul reassoc ninf nsz <2 x float> %864, %837
  %866 = insertelement <2 x float> poison, float %818, i64 0
  %867 = shufflevector <2 x float> %866, <2 x float> poison, <2 x i32> zeroinitializer
  %868 = fmul reassoc ninf nsz <2 x float> %865, %867
  %869 = fadd reassoc ninf nsz <2 x float> %868, %834
  store <2 x float> %869, <2 x float>* %833, align 4
  %870 = load float, float* %822, align 4
  %871 = load <2 x float>, <2 x float>* %835, align 4
  %872 = insertelement <2 x float> poison, float %870, i64 0
  %873 = shufflevector <2 x float> %872, <2 x float> poison, <2 x i32> zeroinitializer
  %874 = fmul reassoc ninf nsz <2 x float> %865, %873
  %875 = fsub reassoc ninf nsz <2 x float> %871, %874
  %876 = fmul reassoc ninf nsz float %859, %870
  %877 = fsub reassoc ninf nsz float %862, %876
  store <2 x float> %875, <2 x float>* %835, align 4
  store float %877, float* %831, align 4
  br label %after_if164

after_if164:                                      ; preds = %for_loop_body155, %true_block162
  %indvars.iv.next3726 = add nsw i64 %indvars.iv3725, 1
  %exitcond3729.not = icmp eq i64 %wide.trip.count3728, %indvars.iv.next3726
  br i1 %exitcond3729.not, label %after_for157.loopexit, label %for_loop_body155

for_loop_body169:                                 ; preds = %for_loop_body169.lr.ph, %after_if178
  %indvars.iv3720 = phi i64 [ %851, %for_loop_body169.lr.ph ], [ %indvars.iv.next3721, %after_if178 ]
  %878 = shl i64 %indvars.iv3720, 3
  %scevgep4150 = getelementptr i8, i8* %getch.i515, i64 %878
  %scevgep41504151 = bitcast i8* %scevgep4150 to i32*
  %scevgep4152 = getelementptr i32, i32* %scevgep41504151, i64 -16384
  %879 = load i32, i32* %scevgep4152, align 4
  %scevgep4149 = getelementptr i32, i32* %scevgep41504151, i64 -16383
  %880 = load i32, i32* %scevgep4149, align 4
  %881 = sext i32 %879 to i64
  %882 = shl nsw i64 %881, 2
  %883 = getelementptr inbounds i8, i8* %getch.i520, i64 %882
  %884 = bitcast i8* %883 to float*
  %885 = load float, float* %884, align 4
  %886 = sext i32 %880 to i64
  %887 = shl nsw i64 %886, 2
  %888 = getelementptr inbounds i8, i8* %getch.i520, i64 %887
  %889 = bitcast i8* %888 to float*
  %890 = load float, float* %889, align 4
  %891 = fadd reassoc ninf nsz float %890, %885
  %892 = mul nsw i64 %881, 12
  %893 = getelementptr inbounds i8, i8* %48, i64 %892
  %getch.i518 = getelementptr i8, i8* %893, i64 8
  %894 = bitcast i8* %getch.i518 to float*
  %895 = load float, float* %894, align 4
  %896 = mul nsw i64 %886, 12
  %897 = getelementptr inbounds i8, i8* %48, i64 %896
  %getch.i516 = getelementptr i8, i8* %897, i64 8
  %898 = bitcast i8* %getch.i516 to float*
  %899 = load float, float* %898, align 4
  %900 = bitcast i8* %893 to <2 x float>*
  %901 = load <2 x float>, <2 x float>* %900, align 4
  %902 = bitcast i8* %897 to <2 x float>*
  %903 = load <2 x float>, <2 x float>* %902, align 4
  %904 = fsub reassoc ninf nsz <2 x float> %901, %903
  %905 = fsub reassoc ninf nsz float %895, %899
  %906 = fmul reassoc ninf nsz <2 x float> %904, %904
  %907 = fmul reassoc ninf nsz float %905, %905
  %shift3802 = shufflevector <2 x float> %906, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %908 = fadd reassoc ninf nsz <2 x float> %shift3802, %906
  %909 = extractelement <2 x float> %908, i64 0
  %910 = fadd reassoc ninf nsz float %909, %907
  %911 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %910)
  %912 = fcmp reassoc ninf nsz ogt float %891, 0.000000e+00
  %913 = fcmp reassoc ninf nsz ogt float %911, 0x3E112E0BE0000000
  %.0195 = select i1 %912, i1 %913, i1 false
  br i1 %.0195, label %true_block176, label %after_if178

after_for171.loopexit:                            ; preds = %after_if178
  br label %after_for171

after_for171:                                     ; preds = %after_for171.loopexit, %after_for157
  %914 = getelementptr i8, i8* %48, i64 208952
  %915 = bitcast i8* %914 to i32*
  %916 = load i32, i32* %915, align 4
  %917 = icmp slt i32 %849, %916
  br i1 %917, label %for_loop_body183.lr.ph, label %after_for185

for_loop_body183.lr.ph:                           ; preds = %after_for171
  %getch.i511 = getelementptr i8, i8* %48, i64 40960
  %getch.i506 = getelementptr i8, i8* %48, i64 143360
  %918 = sext i32 %849 to i64
  %wide.trip.count3718 = sext i32 %916 to i64
  br label %for_loop_body183

true_block176:                                    ; preds = %for_loop_body169
  %919 = shl i64 %indvars.iv3720, 2
  %scevgep4153 = getelementptr i8, i8* %getch.i515, i64 %919
  %scevgep41534154 = bitcast i8* %scevgep4153 to float*
  %920 = load float, float* %scevgep41534154, align 4
  %neg179 = fsub reassoc ninf nsz float %920, %911
  %scevgep4157 = getelementptr float, float* %scevgep41534154, i64 8192
  %921 = load float, float* %scevgep4157, align 4
  %922 = fmul reassoc ninf nsz float %921, %44
  %923 = fadd reassoc ninf nsz float %922, %891
  %924 = fdiv reassoc ninf nsz float %neg179, %923
  %925 = fdiv reassoc ninf nsz float %924, %911
  %926 = fmul reassoc ninf nsz float %925, %905
  %927 = fmul reassoc ninf nsz float %926, %885
  %928 = fadd reassoc ninf nsz float %927, %895
  store float %928, float* %894, align 4
  %929 = load float, float* %898, align 4
  %930 = insertelement <2 x float> poison, float %925, i64 0
  %931 = shufflevector <2 x float> %930, <2 x float> poison, <2 x i32> zeroinitializer
  %932 = fmul reassoc ninf nsz <2 x float> %931, %904
  %933 = insertelement <2 x float> poison, float %885, i64 0
  %934 = shufflevector <2 x float> %933, <2 x float> poison, <2 x i32> zeroinitializer
  %935 = fmul reassoc ninf nsz <2 x float> %932, %934
  %936 = fadd reassoc ninf nsz <2 x float> %935, %901
  store <2 x float> %936, <2 x float>* %900, align 4
  %937 = load float, float* %889, align 4
  %938 = load <2 x float>, <2 x float>* %902, align 4
  %939 = insertelement <2 x float> poison, float %937, i64 0
  %940 = shufflevector <2 x float> %939, <2 x float> poison, <2 x i32> zeroinitializer
  %941 = fmul reassoc ninf nsz <2 x float> %932, %940
  %942 = fsub reassoc ninf nsz <2 x float> %938, %941
  %943 = fmul reassoc ninf nsz float %926, %937
  %944 = fsub reassoc ninf nsz float %929, %943
  store <2 x float> %942, <2 x float>* %902, align 4
  store float %944, float* %898, align 4
  br label %after_if178

after_if178:                                      ; preds = %for_loop_body169, %true_block176
  %indvars.iv.next3721 = add nsw i64 %indvars.iv3720, 1
  %exitcond3724.not = icmp eq i64 %wide.trip.count3723, %indvars.iv.next3721
  br i1 %exitcond3724.not, label %after_for171.loopexit, label %for_loop_body169

for_loop_body183:                                 ; preds = %for_loop_body183.lr.ph, %after_if192
  %indvars.iv3715 = phi i64 [ %918, %for_loop_body183.lr.ph ], [ %indvars.iv.next3716, %after_if192 ]
  %945 = shl i64 %indvars.iv3715, 3
  %scevgep4139 = getelementptr i8, i8* %getch.i506, i64 %945
  %scevgep41394140 = bitcast i8* %scevgep4139 to i32*
  %scevgep4141 = getelementptr i32, i32* %scevgep41394140, i64 -16384
  %946 = load i32, i32* %scevgep4141, align 4
  %scevgep4138 = getelementptr i32, i32* %scevgep41394140, i64 -16383
  %947 = load i32, i32* %scevgep4138, align 4
  %948 = sext i32 %946 to i64
  %949 = shl nsw i64 %948, 2
  %950 = getelementptr inbounds i8, i8* %getch.i511, i64 %949
  %951 = bitcast i8* %950 to float*
  %952 = load float, float* %951, align 4
  %953 = sext i32 %947 to i64
  %954 = shl nsw i64 %953, 2
  %955 = getelementptr inbounds i8, i8* %getch.i511, i64 %954
  %956 = bitcast i8* %955 to float*
  %957 = load float, float* %956, align 4
  %958 = fadd reassoc ninf nsz float %957, %952
  %959 = mul nsw i64 %948, 12
  %960 = getelementptr inbounds i8, i8* %48, i64 %959
  %getch.i509 = getelementptr i8, i8* %960, i64 8
  %961 = bitcast i8* %getch.i509 to float*
  %962 = load float, float* %961, align 4
  %963 = mul nsw i64 %953, 12
  %964 = getelementptr inbounds i8, i8* %48, i64 %963
  %getch.i507 = getelementptr i8, i8* %964, i64 8
  %965 = bitcast i8* %getch.i507 to float*
  %966 = load float, float* %965, align 4
  %967 = bitcast i8* %960 to <2 x float>*
  %968 = load <2 x float>, <2 x float>* %967, align 4
  %969 = bitcast i8* %964 to <2 x float>*
  %970 = load <2 x float>, <2 x float>* %969, align 4
  %971 = fsub reassoc ninf nsz <2 x float> %968, %970
  %972 = fsub reassoc ninf nsz float %962, %966
  %973 = fmul reassoc ninf nsz <2 x float> %971, %971
  %974 = fmul reassoc ninf nsz float %972, %972
  %shift3803 = shufflevector <2 x float> %973, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %975 = fadd reassoc ninf nsz <2 x float> %shift3803, %973
  %976 = extractelement <2 x float> %975, i64 0
  %977 = fadd reassoc ninf nsz float %976, %974
  %978 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %977)
  %979 = fcmp reassoc ninf nsz ogt float %958, 0.000000e+00
  %980 = fcmp reassoc ninf nsz ogt float %978, 0x3E112E0BE0000000
  %.0193 = select i1 %979, i1 %980, i1 false
  br i1 %.0193, label %true_block190, label %after_if192

after_for185.loopexit:                            ; preds = %after_if192
  br label %after_for185

after_for185:                                     ; preds = %after_for185.loopexit, %after_for171
  %981 = getelementptr i8, i8* %48, i64 208956
  %982 = bitcast i8* %981 to i32*
  %983 = load i32, i32* %982, align 4
  %984 = icmp slt i32 %916, %983
  br i1 %984, label %for_loop_body197.lr.ph, label %after_for199

for_loop_body197.lr.ph:                           ; preds = %after_for185
  %getch.i502 = getelementptr i8, i8* %48, i64 40960
  %getch.i497 = getelementptr i8, i8* %48, i64 143360
  %985 = sext i32 %916 to i64
  %wide.trip.count3713 = sext i32 %983 to i64
  br label %for_loop_body197

true_block190:                                    ; preds = %for_loop_body183
  %986 = shl i64 %indvars.iv3715, 2
  %scevgep4142 = getelementptr i8, i8* %getch.i506, i64 %986
  %scevgep41424143 = bitcast i8* %scevgep4142 to float*
  %987 = load float, float* %scevgep41424143, align 4
  %neg193 = fsub reassoc ninf nsz float %987, %978
  %scevgep4146 = getelementptr float, float* %scevgep41424143, i64 8192
  %988 = load float, float* %scevgep4146, align 4
  %989 = fmul reassoc ninf nsz float %988, %44
  %990 = fadd reassoc ninf nsz float %989, %958
  %991 = fdiv reassoc ninf nsz float %neg193, %990
  %992 = fdiv reassoc ninf nsz float %991, %978
  %993 = fmul reassoc ninf nsz float %992, %972
  %994 = fmul reassoc ninf nsz float %993, %952
  %995 = fadd reassoc ninf nsz float %994, %962
  store float %995, float* %961, align 4
  %996 = load float, float* %965, align 4
  %997 = insertelement <2 x float> poison, float %992, i64 0
  %998 = shufflevector <2 x float> %997, <2 x float> poison, <2 x i32> zeroinitializer
  %999 = fmul reassoc ninf nsz <2 x float> %998, %971
  %1000 = insertelement <2 x float> poison, float %952, i64 0
  %1001 = shufflevector <2 x float> %1000, <2 x float> poison, <2 x i32> zeroinitializer
  %1002 = fmul reassoc ninf nsz <2 x float> %999, %1001
  %1003 = fadd reassoc ninf nsz <2 x float> %1002, %968
  store <2 x float> %1003, <2 x float>* %967, align 4
  %1004 = load float, float* %956, align 4
  %1005 = load <2 x float>, <2 x float>* %969, align 4
  %1006 = insertelement <2 x float> poison, float %1004, i64 0
  %1007 = shufflevector <2 x float> %1006, <2 x float> poison, <2 x i32> zeroinitializer
  %1008 = fmul reassoc ninf nsz <2 x float> %999, %1007
  %1009 = fsub reassoc ninf nsz <2 x float> %1005, %1008
  %1010 = fmul reassoc ninf nsz float %993, %1004
  %1011 = fsub reassoc ninf nsz float %996, %1010
  store <2 x float> %1009, <2 x float>* %969, align 4
  store float %1011, float* %965, align 4
  br label %after_if192

after_if192:                                      ; preds = %for_loop_body183, %true_block190
  %indvars.iv.next3716 = add nsw i64 %indvars.iv3715, 1
  %exitcond3719.not = icmp eq i64 %wide.trip.count3718, %indvars.iv.next3716
  br i1 %exitcond3719.not, label %after_for185.loopexit, label %for_loop_body183

for_loop_body197:                                 ; preds = %for_loop_body197.lr.ph, %after_if206
  %indvars.iv3710 = phi i64 [ %985, %for_loop_body197.lr.ph ], [ %indvars.iv.next3711, %after_if206 ]
  %1012 = shl i64 %indvars.iv3710, 3
  %scevgep4128 = getelementptr i8, i8* %getch.i497, i64 %1012
  %scevgep41284129 = bitcast i8* %scevgep4128 to i32*
  %scevgep4130 = getelementptr i32, i32* %scevgep41284129, i64 -16384
  %1013 = load i32, i32* %scevgep4130, align 4
  %scevgep4127 = getelementptr i32, i32* %scevgep41284129, i64 -16383
  %1014 = load i32, i32* %scevgep4127, align 4
  %1015 = sext i32 %1013 to i64
  %1016 = shl nsw i64 %1015, 2
  %1017 = getelementptr inbounds i8, i8* %getch.i502, i64 %1016
  %1018 = bitcast i8* %1017 to float*
  %1019 = load float, float* %1018, align 4
  %1020 = sext i32 %1014 to i64
  %1021 = shl nsw i64 %1020, 2
  %1022 = getelementptr inbounds i8, i8* %getch.i502, i64 %1021
  %1023 = bitcast i8* %1022 to float*
  %1024 = load float, float* %1023, align 4
  %1025 = fadd reassoc ninf nsz float %1024, %1019
  %1026 = mul nsw i64 %1015, 12
  %1027 = getelementptr inbounds i8, i8* %48, i64 %1026
  %getch.i500 = getelementptr i8, i8* %1027, i64 8
  %1028 = bitcast i8* %getch.i500 to float*
  %1029 = load float, float* %1028, align 4
  %1030 = mul nsw i64 %1020, 12
  %1031 = getelementptr inbounds i8, i8* %48, i64 %1030
  %getch.i498 = getelementptr i8, i8* %1031, i64 8
  %1032 = bitcast i8* %getch.i498 to float*
  %1033 = load float, float* %1032, align 4
  %1034 = bitcast i8* %1027 to <2 x float>*
  %1035 = load <2 x float>, <2 x float>* %1034, align 4
  %1036 = bitcast i8* %1031 to <2 x float>*
  %1037 = load <2 x float>, <2 x float>* %1036, align 4
  %1038 = fsub reassoc ninf nsz <2 x float> %1035, %1037
  %1039 = fsub reassoc ninf nsz float %1029, %1033
  %1040 = fmul reassoc ninf nsz <2 x float> %1038, %1038
  %1041 = fmul reassoc ninf nsz float %1039, %1039
  %shift3804 = shufflevector <2 x float> %1040, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1042 = fadd reassoc ninf nsz <2 x float> %shift3804, %1040
  %1043 = extractelement <2 x float> %1042, i64 0
  %1044 = fadd reassoc ninf nsz float %1043, %1041
  %1045 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1044)
  %1046 = fcmp reassoc ninf nsz ogt float %1025, 0.000000e+00
  %1047 = fcmp reassoc ninf nsz ogt float %1045, 0x3E112E0BE0000000
  %.0191 = select i1 %1046, i1 %1047, i1 false
  br i1 %.0191, label %true_block204, label %after_if206

after_for199.loopexit:                            ; preds = %after_if206
  br label %after_for199

after_for199:                                     ; preds = %after_for199.loopexit, %after_for185
  %1048 = getelementptr i8, i8* %48, i64 208960
  %1049 = bitcast i8* %1048 to i32*
  %1050 = load i32, i32* %1049, align 4
  %1051 = icmp slt i32 %983, %1050
  br i1 %1051, label %for_loop_body211.lr.ph, label %after_for213

for_loop_body211.lr.ph:                           ; preds = %after_for199
  %getch.i493 = getelementptr i8, i8* %48, i64 40960
  %getch.i488 = getelementptr i8, i8* %48, i64 143360
  %1052 = sext i32 %983 to i64
  %wide.trip.count3708 = sext i32 %1050 to i64
  br label %for_loop_body211

true_block204:                                    ; preds = %for_loop_body197
  %1053 = shl i64 %indvars.iv3710, 2
  %scevgep4131 = getelementptr i8, i8* %getch.i497, i64 %1053
  %scevgep41314132 = bitcast i8* %scevgep4131 to float*
  %1054 = load float, float* %scevgep41314132, align 4
  %neg207 = fsub reassoc ninf nsz float %1054, %1045
  %scevgep4135 = getelementptr float, float* %scevgep41314132, i64 8192
  %1055 = load float, float* %scevgep4135, align 4
  %1056 = fmul reassoc ninf nsz float %1055, %44
  %1057 = fadd reassoc ninf nsz float %1056, %1025
  %1058 = fdiv reassoc ninf nsz float %neg207, %1057
  %1059 = fdiv reassoc ninf nsz float %1058, %1045
  %1060 = fmul reassoc ninf nsz float %1059, %1039
  %1061 = fmul reassoc ninf nsz float %1060, %1019
  %1062 = fadd reassoc ninf nsz float %1061, %1029
  store float %1062, float* %1028, align 4
  %1063 = load float, float* %1032, align 4
  %1064 = insertelement <2 x float> poison, float %1059, i64 0
  %1065 = shufflevector <2 x float> %1064, <2 x float> poison, <2 x i32> zeroinitializer
  %1066 = fmul reassoc ninf nsz <2 x float> %1065, %1038
  %1067 = insertelement <2 x float> poison, float %1019, i64 0
  %1068 = shufflevector <2 x float> %1067, <2 x float> poison, <2 x i32> zeroinitializer
  %1069 = fmul reassoc ninf nsz <2 x float> %1066, %1068
  %1070 = fadd reassoc ninf nsz <2 x float> %1069, %1035
  store <2 x float> %1070, <2 x float>* %1034, align 4
  %1071 = load float, float* %1023, align 4
  %1072 = load <2 x float>, <2 x float>* %1036, align 4
  %1073 = insertelement <2 x float> poison, float %1071, i64 0
  %1074 = shufflevector <2 x float> %1073, <2 x float> poison, <2 x i32> zeroinitializer
  %1075 = fmul reassoc ninf nsz <2 x float> %1066, %1074
  %1076 = fsub reassoc ninf nsz <2 x float> %1072, %1075
  %1077 = fmul reassoc ninf nsz float %1060, %1071
  %1078 = fsub reassoc ninf nsz float %1063, %1077
  store <2 x float> %1076, <2 x float>* %1036, align 4
  store float %1078, float* %1032, align 4
  br label %after_if206

after_if206:                                      ; preds = %for_loop_body197, %true_block204
  %indvars.iv.next3711 = add nsw i64 %indvars.iv3710, 1
  %exitcond3714.not = icmp eq i64 %wide.trip.count3713, %indvars.iv.next3711
  br i1 %exitcond3714.not, label %after_for199.loopexit, label %for_loop_body197

for_loop_body211:                                 ; preds = %for_loop_body211.lr.ph, %after_if220
  %indvars.iv3705 = phi i64 [ %1052, %for_loop_body211.lr.ph ], [ %indvars.iv.next3706, %after_if220 ]
  %1079 = shl i64 %indvars.iv3705, 3
  %scevgep4117 = getelementptr i8, i8* %getch.i488, i64 %1079
  %scevgep41174118 = bitcast i8* %scevgep4117 to i32*
  %scevgep4119 = getelementptr i32, i32* %scevgep41174118, i64 -16384
  %1080 = load i32, i32* %scevgep4119, align 4
  %scevgep4116 = getelementptr i32, i32* %scevgep41174118, i64 -16383
  %1081 = load i32, i32* %scevgep4116, align 4
  %1082 = sext i32 %1080 to i64
  %1083 = shl nsw i64 %1082, 2
  %1084 = getelementptr inbounds i8, i8* %getch.i493, i64 %1083
  %1085 = bitcast i8* %1084 to float*
  %1086 = load float, float* %1085, align 4
  %1087 = sext i32 %1081 to i64
  %1088 = shl nsw i64 %1087, 2
  %1089 = getelementptr inbounds i8, i8* %getch.i493, i64 %1088
  %1090 = bitcast i8* %1089 to float*
  %1091 = load float, float* %1090, align 4
  %1092 = fadd reassoc ninf nsz float %1091, %1086
  %1093 = mul nsw i64 %1082, 12
  %1094 = getelementptr inbounds i8, i8* %48, i64 %1093
  %getch.i491 = getelementptr i8, i8* %1094, i64 8
  %1095 = bitcast i8* %getch.i491 to float*
  %1096 = load float, float* %1095, align 4
  %1097 = mul nsw i64 %1087, 12
  %1098 = getelementptr inbounds i8, i8* %48, i64 %1097
  %getch.i489 = getelementptr i8, i8* %1098, i64 8
  %1099 = bitcast i8* %getch.i489 to float*
  %1100 = load float, float* %1099, align 4
  %1101 = bitcast i8* %1094 to <2 x float>*
  %1102 = load <2 x float>, <2 x float>* %1101, align 4
  %1103 = bitcast i8* %1098 to <2 x float>*
  %1104 = load <2 x float>, <2 x float>* %1103, align 4
  %1105 = fsub reassoc ninf nsz <2 x float> %1102, %1104
  %1106 = fsub reassoc ninf nsz float %1096, %1100
  %1107 = fmul reassoc ninf nsz <2 x float> %1105, %1105
  %1108 = fmul reassoc ninf nsz float %1106, %1106
  %shift3805 = shufflevector <2 x float> %1107, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1109 = fadd reassoc ninf nsz <2 x float> %shift3805, %1107
  %1110 = extractelement <2 x float> %1109, i64 0
  %1111 = fadd reassoc ninf nsz float %1110, %1108
  %1112 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1111)
  %1113 = fcmp reassoc ninf nsz ogt float %1092, 0.000000e+00
  %1114 = fcmp reassoc ninf nsz ogt float %1112, 0x3E112E0BE0000000
  %.0189 = select i1 %1113, i1 %1114, i1 false
  br i1 %.0189, label %true_block218, label %after_if220

after_for213.loopexit:                            ; preds = %after_if220
  br label %after_for213

after_for213:                                     ; preds = %after_for213.loopexit, %after_for199
  %1115 = getelementptr i8, i8* %48, i64 208964
  %1116 = bitcast i8* %1115 to i32*
  %1117 = load i32, i32* %1116, align 4
  %1118 = icmp slt i32 %1050, %1117
  br i1 %1118, label %for_loop_body225.lr.ph, label %after_for227

for_loop_body225.lr.ph:                           ; preds = %after_for213
  %getch.i484 = getelementptr i8, i8* %48, i64 40960
  %getch.i479 = getelementptr i8, i8* %48, i64 143360
  %1119 = sext i32 %1050 to i64
  %wide.trip.count3703 = sext i32 %1117 to i64
  br label %for_loop_body225

true_block218:                                    ; preds = %for_loop_body211
  %1120 = shl i64 %indvars.iv3705, 2
  %scevgep4120 = getelementptr i8, i8* %getch.i488, i64 %1120
  %scevgep41204121 = bitcast i8* %scevgep4120 to float*
  %1121 = load float, float* %scevgep41204121, align 4
  %neg221 = fsub reassoc ninf nsz float %1121, %1112
  %scevgep4124 = getelementptr float, float* %scevgep41204121, i64 8192
  %1122 = load float, float* %scevgep4124, align 4
  %1123 = fmul reassoc ninf nsz float %1122, %44
  %1124 = fadd reassoc ninf nsz float %1123, %1092
  %1125 = fdiv reassoc ninf nsz float %neg221, %1124
  %1126 = fdiv reassoc ninf nsz float %1125, %1112
  %1127 = fmul reassoc ninf nsz float %1126, %1106
  %1128 = fmul reassoc ninf nsz float %1127, %1086
  %1129 = fadd reassoc ninf nsz float %1128, %1096
  store float %1129, float* %1095, align 4
  %1130 = load float, float* %1099, align 4
  %1131 = insertelement <2 x float> poison, float %1126, i64 0
  %1132 = shufflevector <2 x float> %1131, <2 x float> poison, <2 x i32> zeroinitializer
  %1133 = fmul reassoc ninf nsz <2 x float> %1132, %1105
  %1134 = insertelement <2 x float> poison, float %1086, i64 0
  %1135 = shufflevector <2 x float> %1134, <2 x float> poison, <2 x i32> zeroinitializer
  %1136 = fmul reassoc ninf nsz <2 x float> %1133, %1135
  %1137 = fadd reassoc ninf nsz <2 x float> %1136, %1102
  store <2 x float> %1137, <2 x float>* %1101, align 4
  %1138 = load float, float* %1090, align 4
  %1139 = load <2 x float>, <2 x float>* %1103, align 4
  %1140 = insertelement <2 x float> poison, float %1138, i64 0
  %1141 = shufflevector <2 x float> %1140, <2 x float> poison, <2 x i32> zeroinitializer
  %1142 = fmul reassoc ninf nsz <2 x float> %1133, %1141
  %1143 = fsub reassoc ninf nsz <2 x float> %1139, %1142
  %1144 = fmul reassoc ninf nsz float %1127, %1138
  %1145 = fsub reassoc ninf nsz float %1130, %1144
  store <2 x float> %1143, <2 x float>* %1103, align 4
  store float %1145, float* %1099, align 4
  br label %after_if220

after_if220:                                      ; preds = %for_loop_body211, %true_block218
  %indvars.iv.next3706 = add nsw i64 %indvars.iv3705, 1
  %exitcond3709.not = icmp eq i64 %wide.trip.count3708, %indvars.iv.next3706
  br i1 %exitcond3709.not, label %after_for213.loopexit, label %for_loop_body211

for_loop_body225:                                 ; preds = %for_loop_body225.lr.ph, %after_if234
  %indvars.iv3700 = phi i64 [ %1119, %for_loop_body225.lr.ph ], [ %indvars.iv.next3701, %after_if234 ]
  %1146 = shl i64 %indvars.iv3700, 3
  %scevgep4106 = getelementptr i8, i8* %getch.i479, i64 %1146
  %scevgep41064107 = bitcast i8* %scevgep4106 to i32*
  %scevgep4108 = getelementptr i32, i32* %scevgep41064107, i64 -16384
  %1147 = load i32, i32* %scevgep4108, align 4
  %scevgep4105 = getelementptr i32, i32* %scevgep41064107, i64 -16383
  %1148 = load i32, i32* %scevgep4105, align 4
  %1149 = sext i32 %1147 to i64
  %1150 = shl nsw i64 %1149, 2
  %1151 = getelementptr inbounds i8, i8* %getch.i484, i64 %1150
  %1152 = bitcast i8* %1151 to float*
  %1153 = load float, float* %1152, align 4
  %1154 = sext i32 %1148 to i64
  %1155 = shl nsw i64 %1154, 2
  %1156 = getelementptr inbounds i8, i8* %getch.i484, i64 %1155
  %1157 = bitcast i8* %1156 to float*
  %1158 = load float, float* %1157, align 4
  %1159 = fadd reassoc ninf nsz float %1158, %1153
  %1160 = mul nsw i64 %1149, 12
  %1161 = getelementptr inbounds i8, i8* %48, i64 %1160
  %getch.i482 = getelementptr i8, i8* %1161, i64 8
  %1162 = bitcast i8* %getch.i482 to float*
  %1163 = load float, float* %1162, align 4
  %1164 = mul nsw i64 %1154, 12
  %1165 = getelementptr inbounds i8, i8* %48, i64 %1164
  %getch.i480 = getelementptr i8, i8* %1165, i64 8
  %1166 = bitcast i8* %getch.i480 to float*
  %1167 = load float, float* %1166, align 4
  %1168 = bitcast i8* %1161 to <2 x float>*
  %1169 = load <2 x float>, <2 x float>* %1168, align 4
  %1170 = bitcast i8* %1165 to <2 x float>*
  %1171 = load <2 x float>, <2 x float>* %1170, align 4
  %1172 = fsub reassoc ninf nsz <2 x float> %1169, %1171
  %1173 = fsub reassoc ninf nsz float %1163, %1167
  %1174 = fmul reassoc ninf nsz <2 x float> %1172, %1172
  %1175 = fmul reassoc ninf nsz float %1173, %1173
  %shift3806 = shufflevector <2 x float> %1174, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1176 = fadd reassoc ninf nsz <2 x float> %shift3806, %1174
  %1177 = extractelement <2 x float> %1176, i64 0
  %1178 = fadd reassoc ninf nsz float %1177, %1175
  %1179 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1178)
  %1180 = fcmp reassoc ninf nsz ogt float %1159, 0.000000e+00
  %1181 = fcmp reassoc ninf nsz ogt float %1179, 0x3E112E0BE0000000
  %.0187 = select i1 %1180, i1 %1181, i1 false
  br i1 %.0187, label %true_block232, label %after_if234

after_for227.loopexit:                            ; preds = %after_if234
  br label %after_for227

after_for227:                                     ; preds = %after_for227.loopexit, %after_for213
  %1182 = getelementptr i8, i8* %48, i64 208968
  %1183 = bitcast i8* %1182 to i32*
  %1184 = load i32, i32* %1183, align 4
  %1185 = icmp slt i32 %1117, %1184
  br i1 %1185, label %for_loop_body239.lr.ph, label %after_for241

for_loop_body239.lr.ph:                           ; preds = %after_for227
  %getch.i475 = getelementptr i8, i8* %48, i64 40960
  %getch.i470 = getelementptr i8, i8* %48, i64 143360
  %1186 = sext i32 %1117 to i64
  %wide.trip.count3698 = sext i32 %1184 to i64
  br label %for_loop_body239

true_block232:                                    ; preds = %for_loop_body225
  %1187 = shl i64 %indvars.iv3700, 2
  %scevgep4109 = getelementptr i8, i8* %getch.i479, i64 %1187
  %scevgep41094110 = bitcast i8* %scevgep4109 to float*
  %1188 = load float, float* %scevgep41094110, align 4
  %neg235 = fsub reassoc ninf nsz float %1188, %1179
  %scevgep4113 = getelementptr float, float* %scevgep41094110, i64 8192
  %1189 = load float, float* %scevgep4113, align 4
  %1190 = fmul reassoc ninf nsz float %1189, %44
  %1191 = fadd reassoc ninf nsz float %1190, %1159
  %1192 = fdiv reassoc ninf nsz float %neg235, %1191
  %1193 = fdiv reassoc ninf nsz float %1192, %1179
  %1194 = fmul reassoc ninf nsz float %1193, %1173
  %1195 = fmul reassoc ninf nsz float %1194, %1153
  %1196 = fadd reassoc ninf nsz float %1195, %1163
  store float %1196, float* %1162, align 4
  %1197 = load float, float* %1166, align 4
  %1198 = insertelement <2 x float> poison, float %1193, i64 0
  %1199 = shufflevector <2 x float> %1198, <2 x float> poison, <2 x i32> zeroinitializer
  %1200 = fmul reassoc ninf nsz <2 x float> %1199, %1172
  %1201 = insertelement <2 x float> poison, float %1153, i64 0
  %1202 = shufflevector <2 x float> %1201, <2 x float> poison, <2 x i32> zeroinitializer
  %1203 = fmul reassoc ninf nsz <2 x float> %1200, %1202
  %1204 = fadd reassoc ninf nsz <2 x float> %1203, %1169
  store <2 x float> %1204, <2 x float>* %1168, align 4
  %1205 = load float, float* %1157, align 4
  %1206 = load <2 x float>, <2 x float>* %1170, align 4
  %1207 = insertelement <2 x float> poison, float %1205, i64 0
  %1208 = shufflevector <2 x float> %1207, <2 x float> poison, <2 x i32> zeroinitializer
  %1209 = fmul reassoc ninf nsz <2 x float> %1200, %1208
  %1210 = fsub reassoc ninf nsz <2 x float> %1206, %1209
  %1211 = fmul reassoc ninf nsz float %1194, %1205
  %1212 = fsub reassoc ninf nsz float %1197, %1211
  store <2 x float> %1210, <2 x float>* %1170, align 4
  store float %1212, float* %1166, align 4
  br label %after_if234

after_if234:                                      ; preds = %for_loop_body225, %true_block232
  %indvars.iv.next3701 = add nsw i64 %indvars.iv3700, 1
  %exitcond3704.not = icmp eq i64 %wide.trip.count3703, %indvars.iv.next3701
  br i1 %exitcond3704.not, label %after_for227.loopexit, label %for_loop_body225

for_loop_body239:                                 ; preds = %for_loop_body239.lr.ph, %after_if248
  %indvars.iv3695 = phi i64 [ %1186, %for_loop_body239.lr.ph ], [ %indvars.iv.next3696, %after_if248 ]
  %1213 = shl i64 %indvars.iv3695, 3
  %scevgep4095 = getelementptr i8, i8* %getch.i470, i64 %1213
  %scevgep40954096 = bitcast i8* %scevgep4095 to i32*
  %scevgep4097 = getelementptr i32, i32* %scevgep40954096, i64 -16384
  %1214 = load i32, i32* %scevgep4097, align 4
  %scevgep4094 = getelementptr i32, i32* %scevgep40954096, i64 -16383
  %1215 = load i32, i32* %scevgep4094, align 4
  %1216 = sext i32 %1214 to i64
  %1217 = shl nsw i64 %1216, 2
  %1218 = getelementptr inbounds i8, i8* %getch.i475, i64 %1217
  %1219 = bitcast i8* %1218 to float*
  %1220 = load float, float* %1219, align 4
  %1221 = sext i32 %1215 to i64
  %1222 = shl nsw i64 %1221, 2
  %1223 = getelementptr inbounds i8, i8* %getch.i475, i64 %1222
  %1224 = bitcast i8* %1223 to float*
  %1225 = load float, float* %1224, align 4
  %1226 = fadd reassoc ninf nsz float %1225, %1220
  %1227 = mul nsw i64 %1216, 12
  %1228 = getelementptr inbounds i8, i8* %48, i64 %1227
  %getch.i473 = getelementptr i8, i8* %1228, i64 8
  %1229 = bitcast i8* %getch.i473 to float*
  %1230 = load float, float* %1229, align 4
  %1231 = mul nsw i64 %1221, 12
  %1232 = getelementptr inbounds i8, i8* %48, i64 %1231
  %getch.i471 = getelementptr i8, i8* %1232, i64 8
  %1233 = bitcast i8* %getch.i471 to float*
  %1234 = load float, float* %1233, align 4
  %1235 = bitcast i8* %1228 to <2 x float>*
  %1236 = load <2 x float>, <2 x float>* %1235, align 4
  %1237 = bitcast i8* %1232 to <2 x float>*
  %1238 = load <2 x float>, <2 x float>* %1237, align 4
  %1239 = fsub reassoc ninf nsz <2 x float> %1236, %1238
  %1240 = fsub reassoc ninf nsz float %1230, %1234
  %1241 = fmul reassoc ninf nsz <2 x float> %1239, %1239
  %1242 = fmul reassoc ninf nsz float %1240, %1240
  %shift3807 = shufflevector <2 x float> %1241, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1243 = fadd reassoc ninf nsz <2 x float> %shift3807, %1241
  %1244 = extractelement <2 x float> %1243, i64 0
  %1245 = fadd reassoc ninf nsz float %1244, %1242
  %1246 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1245)
  %1247 = fcmp reassoc ninf nsz ogt float %1226, 0.000000e+00
  %1248 = fcmp reassoc ninf nsz ogt float %1246, 0x3E112E0BE0000000
  %.0185 = select i1 %1247, i1 %1248, i1 false
  br i1 %.0185, label %true_block246, label %after_if248

after_for241.loopexit:                            ; preds = %after_if248
  br label %after_for241

after_for241:                                     ; preds = %after_for241.loopexit, %after_for227
  %1249 = getelementptr i8, i8* %48, i64 208972
  %1250 = bitcast i8* %1249 to i32*
  %1251 = load i32, i32* %1250, align 4
  %1252 = icmp slt i32 %1184, %1251
  br i1 %1252, label %for_loop_body253.lr.ph, label %after_for255

for_loop_body253.lr.ph:                           ; preds = %after_for241
  %getch.i466 = getelementptr i8, i8* %48, i64 40960
  %getch.i461 = getelementptr i8, i8* %48, i64 143360
  %1253 = sext i32 %1184 to i64
  %wide.trip.count3693 = sext i32 %1251 to i64
  br label %for_loop_body253

true_block246:                                    ; preds = %for_loop_body239
  %1254 = shl i64 %indvars.iv3695, 2
  %scevgep4098 = getelementptr i8, i8* %getch.i470, i64 %1254
  %scevgep40984099 = bitcast i8* %scevgep4098 to float*
  %1255 = load float, float* %scevgep40984099, align 4
  %neg249 = fsub reassoc ninf nsz float %1255, %1246
  %scevgep4102 = getelementptr float, float* %scevgep40984099, i64 8192
  %1256 = load float, float* %scevgep4102, align 4
  %1257 = fmul reassoc ninf nsz float %1256, %44
  %1258 = fadd reassoc ninf nsz float %1257, %1226
  %1259 = fdiv reassoc ninf nsz float %neg249, %1258
  %1260 = fdiv reassoc ninf nsz float %1259, %1246
  %1261 = fmul reassoc ninf nsz float %1260, %1240
  %1262 = fmul reassoc ninf nsz float %1261, %1220
  %1263 = fadd reassoc ninf nsz float %1262, %1230
  store float %1263, float* %1229, align 4
  %1264 = load float, float* %1233, align 4
  %1265 = insertelement <2 x float> poison, float %1260, i64 0
  %1266 = shufflevector <2 x float> %1265, <2 x float> poison, <2 x i32> zeroinitializer
  %1267 = fmul reassoc ninf nsz <2 x float> %1266, %1239
  %1268 = insertelement <2 x float> poison, float %1220, i64 0
  %1269 = shufflevector <2 x float> %1268, <2 x float> poison, <2 x i32> zeroinitializer
  %1270 = fmul reassoc ninf nsz <2 x float> %1267, %1269
  %1271 = fadd reassoc ninf nsz <2 x float> %1270, %1236
  store <2 x float> %1271, <2 x float>* %1235, align 4
  %1272 = load float, float* %1224, align 4
  %1273 = load <2 x float>, <2 x float>* %1237, align 4
  %1274 = insertelement <2 x float> poison, float %1272, i64 0
  %1275 = shufflevector <2 x float> %1274, <2 x float> poison, <2 x i32> zeroinitializer
  %1276 = fmul reassoc ninf nsz <2 x float> %1267, %1275
  %1277 = fsub reassoc ninf nsz <2 x float> %1273, %1276
  %1278 = fmul reassoc ninf nsz float %1261, %1272
  %1279 = fsub reassoc ninf nsz float %1264, %1278
  store <2 x float> %1277, <2 x float>* %1237, align 4
  store float %1279, float* %1233, align 4
  br label %after_if248

after_if248:                                      ; preds = %for_loop_body239, %true_block246
  %indvars.iv.next3696 = add nsw i64 %indvars.iv3695, 1
  %exitcond3699.not = icmp eq i64 %wide.trip.count3698, %indvars.iv.next3696
  br i1 %exitcond3699.not, label %after_for241.loopexit, label %for_loop_body239

for_loop_body253:                                 ; preds = %for_loop_body253.lr.ph, %after_if262
  %indvars.iv3690 = phi i64 [ %1253, %for_loop_body253.lr.ph ], [ %indvars.iv.next3691, %after_if262 ]
  %1280 = shl i64 %indvars.iv3690, 3
  %scevgep4084 = getelementptr i8, i8* %getch.i461, i64 %1280
  %scevgep40844085 = bitcast i8* %scevgep4084 to i32*
  %scevgep4086 = getelementptr i32, i32* %scevgep40844085, i64 -16384
  %1281 = load i32, i32* %scevgep4086, align 4
  %scevgep4083 = getelementptr i32, i32* %scevgep40844085, i64 -16383
  %1282 = load i32, i32* %scevgep4083, align 4
  %1283 = sext i32 %1281 to i64
  %1284 = shl nsw i64 %1283, 2
  %1285 = getelementptr inbounds i8, i8* %getch.i466, i64 %1284
  %1286 = bitcast i8* %1285 to float*
  %1287 = load float, float* %1286, align 4
  %1288 = sext i32 %1282 to i64
  %1289 = shl nsw i64 %1288, 2
  %1290 = getelementptr inbounds i8, i8* %getch.i466, i64 %1289
  %1291 = bitcast i8* %1290 to float*
  %1292 = load float, float* %1291, align 4
  %1293 = fadd reassoc ninf nsz float %1292, %1287
  %1294 = mul nsw i64 %1283, 12
  %1295 = getelementptr inbounds i8, i8* %48, i64 %1294
  %getch.i464 = getelementptr i8, i8* %1295, i64 8
  %1296 = bitcast i8* %getch.i464 to float*
  %1297 = load float, float* %1296, align 4
  %1298 = mul nsw i64 %1288, 12
  %1299 = getelementptr inbounds i8, i8* %48, i64 %1298
  %getch.i462 = getelementptr i8, i8* %1299, i64 8
  %1300 = bitcast i8* %getch.i462 to float*
  %1301 = load float, float* %1300, align 4
  %1302 = bitcast i8* %1295 to <2 x float>*
  %1303 = load <2 x float>, <2 x float>* %1302, align 4
  %1304 = bitcast i8* %1299 to <2 x float>*
  %1305 = load <2 x float>, <2 x float>* %1304, align 4
  %1306 = fsub reassoc ninf nsz <2 x float> %1303, %1305
  %1307 = fsub reassoc ninf nsz float %1297, %1301
  %1308 = fmul reassoc ninf nsz <2 x float> %1306, %1306
  %1309 = fmul reassoc ninf nsz float %1307, %1307
  %shift3808 = shufflevector <2 x float> %1308, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1310 = fadd reassoc ninf nsz <2 x float> %shift3808, %1308
  %1311 = extractelement <2 x float> %1310, i64 0
  %1312 = fadd reassoc ninf nsz float %1311, %1309
  %1313 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1312)
  %1314 = fcmp reassoc ninf nsz ogt float %1293, 0.000000e+00
  %1315 = fcmp reassoc ninf nsz ogt float %1313, 0x3E112E0BE0000000
  %.0183 = select i1 %1314, i1 %1315, i1 false
  br i1 %.0183, label %true_block260, label %after_if262

after_for255.loopexit:                            ; preds = %after_if262
  br label %after_for255

after_for255:                                     ; preds = %after_for255.loopexit, %after_for241
  %1316 = getelementptr i8, i8* %48, i64 208976
  %1317 = bitcast i8* %1316 to i32*
  %1318 = load i32, i32* %1317, align 4
  %1319 = icmp slt i32 %1251, %1318
  br i1 %1319, label %for_loop_body267.lr.ph, label %after_for269

for_loop_body267.lr.ph:                           ; preds = %after_for255
  %getch.i457 = getelementptr i8, i8* %48, i64 40960
  %getch.i452 = getelementptr i8, i8* %48, i64 143360
  %1320 = sext i32 %1251 to i64
  %wide.trip.count3688 = sext i32 %1318 to i64
  br label %for_loop_body267

true_block260:                                    ; preds = %for_loop_body253
  %1321 = shl i64 %indvars.iv3690, 2
  %scevgep4087 = getelementptr i8, i8* %getch.i461, i64 %1321
  %scevgep40874088 = bitcast i8* %scevgep4087 to float*
  %1322 = load float, float* %scevgep40874088, align 4
  %neg263 = fsub reassoc ninf nsz float %1322, %1313
  %scevgep4091 = getelementptr float, float* %scevgep40874088, i64 8192
  %1323 = load float, float* %scevgep4091, align 4
  %1324 = fmul reassoc ninf nsz float %1323, %44
  %1325 = fadd reassoc ninf nsz float %1324, %1293
  %1326 = fdiv reassoc ninf nsz float %neg263, %1325
  %1327 = fdiv reassoc ninf nsz float %1326, %1313
  %1328 = fmul reassoc ninf nsz float %1327, %1307
  %1329 = fmul reassoc ninf nsz float %1328, %1287
  %1330 = fadd reassoc ninf nsz float %1329, %1297
  store float %1330, float* %1296, align 4
  %1331 = load float, float* %1300, align 4
  %1332 = insertelement <2 x float> poison, float %1327, i64 0
  %1333 = shufflevector <2 x float> %1332, <2 x float> poison, <2 x i32> zeroinitializer
  %1334 = fmul reassoc ninf nsz <2 x float> %1333, %1306
  %1335 = insertelement <2 x float> poison, float %1287, i64 0
  %1336 = shufflevector <2 x float> %1335, <2 x float> poison, <2 x i32> zeroinitializer
  %1337 = fmul reassoc ninf nsz <2 x float> %1334, %1336
  %1338 = fadd reassoc ninf nsz <2 x float> %1337, %1303
  store <2 x float> %1338, <2 x float>* %1302, align 4
  %1339 = load float, float* %1291, align 4
  %1340 = load <2 x float>, <2 x float>* %1304, align 4
  %1341 = insertelement <2 x float> poison, float %1339, i64 0
  %1342 = shufflevector <2 x float> %1341, <2 x float> poison, <2 x i32> zeroinitializer
  %1343 = fmul reassoc ninf nsz <2 x float> %1334, %1342
  %1344 = fsub reassoc ninf nsz <2 x float> %1340, %1343
  %1345 = fmul reassoc ninf nsz float %1328, %1339
  %1346 = fsub reassoc ninf nsz float %1331, %1345
  store <2 x float> %1344, <2 x float>* %1304, align 4
  store float %1346, float* %1300, align 4
  br label %after_if262

after_if262:                                      ; preds = %for_loop_body253, %true_block260
  %indvars.iv.next3691 = add nsw i64 %indvars.iv3690, 1
  %exitcond3694.not = icmp eq i64 %wide.trip.count3693, %indvars.iv.next3691
  br i1 %exitcond3694.not, label %after_for255.loopexit, label %for_loop_body253

for_loop_body267:                                 ; preds = %for_loop_body267.lr.ph, %after_if276
  %indvars.iv3685 = phi i64 [ %1320, %for_loop_body267.lr.ph ], [ %indvars.iv.next3686, %after_if276 ]
  %1347 = shl i64 %indvars.iv3685, 3
  %scevgep4073 = getelementptr i8, i8* %getch.i452, i64 %1347
  %scevgep40734074 = bitcast i8* %scevgep4073 to i32*
  %scevgep4075 = getelementptr i32, i32* %scevgep40734074, i64 -16384
  %1348 = load i32, i32* %scevgep4075, align 4
  %scevgep4072 = getelementptr i32, i32* %scevgep40734074, i64 -16383
  %1349 = load i32, i32* %scevgep4072, align 4
  %1350 = sext i32 %1348 to i64
  %1351 = shl nsw i64 %1350, 2
  %1352 = getelementptr inbounds i8, i8* %getch.i457, i64 %1351
  %1353 = bitcast i8* %1352 to float*
  %1354 = load float, float* %1353, align 4
  %1355 = sext i32 %1349 to i64
  %1356 = shl nsw i64 %1355, 2
  %1357 = getelementptr inbounds i8, i8* %getch.i457, i64 %1356
  %1358 = bitcast i8* %1357 to float*
  %1359 = load float, float* %1358, align 4
  %1360 = fadd reassoc ninf nsz float %1359, %1354
  %1361 = mul nsw i64 %1350, 12
  %1362 = getelementptr inbounds i8, i8* %48, i64 %1361
  %getch.i455 = getelementptr i8, i8* %1362, i64 8
  %1363 = bitcast i8* %getch.i455 to float*
  %1364 = load float, float* %1363, align 4
  %1365 = mul nsw i64 %1355, 12
  %1366 = getelementptr inbounds i8, i8* %48, i64 %1365
  %getch.i453 = getelementptr i8, i8* %1366, i64 8
  %1367 = bitcast i8* %getch.i453 to float*
  %1368 = load float, float* %1367, align 4
  %1369 = bitcast i8* %1362 to <2 x float>*
  %1370 = load <2 x float>, <2 x float>* %1369, align 4
  %1371 = bitcast i8* %1366 to <2 x float>*
  %1372 = load <2 x float>, <2 x float>* %1371, align 4
  %1373 = fsub reassoc ninf nsz <2 x float> %1370, %1372
  %1374 = fsub reassoc ninf nsz float %1364, %1368
  %1375 = fmul reassoc ninf nsz <2 x float> %1373, %1373
  %1376 = fmul reassoc ninf nsz float %1374, %1374
  %shift3809 = shufflevector <2 x float> %1375, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1377 = fadd reassoc ninf nsz <2 x float> %shift3809, %1375
  %1378 = extractelement <2 x float> %1377, i64 0
  %1379 = fadd reassoc ninf nsz float %1378, %1376
  %1380 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1379)
  %1381 = fcmp reassoc ninf nsz ogt float %1360, 0.000000e+00
  %1382 = fcmp reassoc ninf nsz ogt float %1380, 0x3E112E0BE0000000
  %.0181 = select i1 %1381, i1 %1382, i1 false
  br i1 %.0181, label %true_block274, label %after_if276

after_for269.loopexit:                            ; preds = %after_if276
  br label %after_for269

after_for269:                                     ; preds = %after_for269.loopexit, %after_for255
  %1383 = getelementptr i8, i8* %48, i64 208980
  %1384 = bitcast i8* %1383 to i32*
  %1385 = load i32, i32* %1384, align 4
  %1386 = icmp slt i32 %1318, %1385
  br i1 %1386, label %for_loop_body281.lr.ph, label %after_for283

for_loop_body281.lr.ph:                           ; preds = %after_for269
  %getch.i448 = getelementptr i8, i8* %48, i64 40960
  %getch.i443 = getelementptr i8, i8* %48, i64 143360
  %1387 = sext i32 %1318 to i64
  %wide.trip.count3683 = sext i32 %1385 to i64
  br label %for_loop_body281

true_block274:                                    ; preds = %for_loop_body267
  %1388 = shl i64 %indvars.iv3685, 2
  %scevgep4076 = getelementptr i8, i8* %getch.i452, i64 %1388
  %scevgep40764077 = bitcast i8* %scevgep4076 to float*
  %1389 = load float, float* %scevgep40764077, align 4
  %neg277 = fsub reassoc ninf nsz float %1389, %1380
  %scevgep4080 = getelementptr float, float* %scevgep40764077, i64 8192
  %1390 = load float, float* %scevgep4080, align 4
  %1391 = fmul reassoc ninf nsz float %1390, %44
  %1392 = fadd reassoc ninf nsz float %1391, %1360
  %1393 = fdiv reassoc ninf nsz float %neg277, %1392
  %1394 = fdiv reassoc ninf nsz float %1393, %1380
  %1395 = fmul reassoc ninf nsz float %1394, %1374
  %1396 = fmul reassoc ninf nsz float %1395, %1354
  %1397 = fadd reassoc ninf nsz float %1396, %1364
  store float %1397, float* %1363, align 4
  %1398 = load float, float* %1367, align 4
  %1399 = insertelement <2 x float> poison, float %1394, i64 0
  %1400 = shufflevector <2 x float> %1399, <2 x float> poison, <2 x i32> zeroinitializer
  %1401 = fmul reassoc ninf nsz <2 x float> %1400, %1373
  %1402 = insertelement <2 x float> poison, float %1354, i64 0
  %1403 = shufflevector <2 x float> %1402, <2 x float> poison, <2 x i32> zeroinitializer
  %1404 = fmul reassoc ninf nsz <2 x float> %1401, %1403
  %1405 = fadd reassoc ninf nsz <2 x float> %1404, %1370
  store <2 x float> %1405, <2 x float>* %1369, align 4
  %1406 = load float, float* %1358, align 4
  %1407 = load <2 x float>, <2 x float>* %1371, align 4
  %1408 = insertelement <2 x float> poison, float %1406, i64 0
  %1409 = shufflevector <2 x float> %1408, <2 x float> poison, <2 x i32> zeroinitializer
  %1410 = fmul reassoc ninf nsz <2 x float> %1401, %1409
  %1411 = fsub reassoc ninf nsz <2 x float> %1407, %1410
  %1412 = fmul reassoc ninf nsz float %1395, %1406
  %1413 = fsub reassoc ninf nsz float %1398, %1412
  store <2 x float> %1411, <2 x float>* %1371, align 4
  store float %1413, float* %1367, align 4
  br label %after_if276

after_if276:                                      ; preds = %for_loop_body267, %true_block274
  %indvars.iv.next3686 = add nsw i64 %indvars.iv3685, 1
  %exitcond3689.not = icmp eq i64 %wide.trip.count3688, %indvars.iv.next3686
  br i1 %exitcond3689.not, label %after_for269.loopexit, label %for_loop_body267

for_loop_body281:                                 ; preds = %for_loop_body281.lr.ph, %after_if290
  %indvars.iv3680 = phi i64 [ %1387, %for_loop_body281.lr.ph ], [ %indvars.iv.next3681, %after_if290 ]
  %1414 = shl i64 %indvars.iv3680, 3
  %scevgep4062 = getelementptr i8, i8* %getch.i443, i64 %1414
  %scevgep40624063 = bitcast i8* %scevgep4062 to i32*
  %scevgep4064 = getelementptr i32, i32* %scevgep40624063, i64 -16384
  %1415 = load i32, i32* %scevgep4064, align 4
  %scevgep4061 = getelementptr i32, i32* %scevgep40624063, i64 -16383
  %1416 = load i32, i32* %scevgep4061, align 4
  %1417 = sext i32 %1415 to i64
  %1418 = shl nsw i64 %1417, 2
  %1419 = getelementptr inbounds i8, i8* %getch.i448, i64 %1418
  %1420 = bitcast i8* %1419 to float*
  %1421 = load float, float* %1420, align 4
  %1422 = sext i32 %1416 to i64
  %1423 = shl nsw i64 %1422, 2
  %1424 = getelementptr inbounds i8, i8* %getch.i448, i64 %1423
  %1425 = bitcast i8* %1424 to float*
  %1426 = load float, float* %1425, align 4
  %1427 = fadd reassoc ninf nsz float %1426, %1421
  %1428 = mul nsw i64 %1417, 12
  %1429 = getelementptr inbounds i8, i8* %48, i64 %1428
  %getch.i446 = getelementptr i8, i8* %1429, i64 8
  %1430 = bitcast i8* %getch.i446 to float*
  %1431 = load float, float* %1430, align 4
  %1432 = mul nsw i64 %1422, 12
  %1433 = getelementptr inbounds i8, i8* %48, i64 %1432
  %getch.i444 = getelementptr i8, i8* %1433, i64 8
  %1434 = bitcast i8* %getch.i444 to float*
  %1435 = load float, float* %1434, align 4
  %1436 = bitcast i8* %1429 to <2 x float>*
  %1437 = load <2 x float>, <2 x float>* %1436, align 4
  %1438 = bitcast i8* %1433 to <2 x float>*
  %1439 = load <2 x float>, <2 x float>* %1438, align 4
  %1440 = fsub reassoc ninf nsz <2 x float> %1437, %1439
  %1441 = fsub reassoc ninf nsz float %1431, %1435
  %1442 = fmul reassoc ninf nsz <2 x float> %1440, %1440
  %1443 = fmul reassoc ninf nsz float %1441, %1441
  %shift3810 = shufflevector <2 x float> %1442, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1444 = fadd reassoc ninf nsz <2 x float> %shift3810, %1442
  %1445 = extractelement <2 x float> %1444, i64 0
  %1446 = fadd reassoc ninf nsz float %1445, %1443
  %1447 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1446)
  %1448 = fcmp reassoc ninf nsz ogt float %1427, 0.000000e+00
  %1449 = fcmp reassoc ninf nsz ogt float %1447, 0x3E112E0BE0000000
  %.0179 = select i1 %1448, i1 %1449, i1 false
  br i1 %.0179, label %true_block288, label %after_if290

after_for283.loopexit:                            ; preds = %after_if290
  br label %after_for283

after_for283:                                     ; preds = %after_for283.loopexit, %after_for269
  %1450 = getelementptr i8, i8* %48, i64 208984
  %1451 = bitcast i8* %1450 to i32*
  %1452 = load i32, i32* %1451, align 4
  %1453 = icmp slt i32 %1385, %1452
  br i1 %1453, label %for_loop_body295.lr.ph, label %after_for297

for_loop_body295.lr.ph:                           ; preds = %after_for283
  %getch.i439 = getelementptr i8, i8* %48, i64 40960
  %getch.i434 = getelementptr i8, i8* %48, i64 143360
  %1454 = sext i32 %1385 to i64
  %wide.trip.count3678 = sext i32 %1452 to i64
  br label %for_loop_body295

true_block288:                                    ; preds = %for_loop_body281
  %1455 = shl i64 %indvars.iv3680, 2
  %scevgep4065 = getelementptr i8, i8* %getch.i443, i64 %1455
  %scevgep40654066 = bitcast i8* %scevgep4065 to float*
  %1456 = load float, float* %scevgep40654066, align 4
  %neg291 = fsub reassoc ninf nsz float %1456, %1447
  %scevgep4069 = getelementptr float, float* %scevgep40654066, i64 8192
  %1457 = load float, float* %scevgep4069, align 4
  %1458 = fmul reassoc ninf nsz float %1457, %44
  %1459 = fadd reassoc ninf nsz float %1458, %1427
  %1460 = fdiv reassoc ninf nsz float %neg291, %1459
  %1461 = fdiv reassoc ninf nsz float %1460, %1447
  %1462 = fmul reassoc ninf nsz float %1461, %1441
  %1463 = fmul reassoc ninf nsz float %1462, %1421
  %1464 = fadd reassoc ninf nsz float %1463, %1431
  store float %1464, float* %1430, align 4
  %1465 = load float, float* %1434, align 4
  %1466 = insertelement <2 x float> poison, float %1461, i64 0
  %1467 = shufflevector <2 x float> %1466, <2 x float> poison, <2 x i32> zeroinitializer
  %1468 = fmul reassoc ninf nsz <2 x float> %1467, %1440
  %1469 = insertelement <2 x float> poison, float %1421, i64 0
  %1470 = shufflevector <2 x float> %1469, <2 x float> poison, <2 x i32> zeroinitializer
  %1471 = fmul reassoc ninf nsz <2 x float> %1468, %1470
  %1472 = fadd reassoc ninf nsz <2 x float> %1471, %1437
  store <2 x float> %1472, <2 x float>* %1436, align 4
  %1473 = load float, float* %1425, align 4
  %1474 = load <2 x float>, <2 x float>* %1438, align 4
  %1475 = insertelement <2 x float> poison, float %1473, i64 0
  %1476 = shufflevector <2 x float> %1475, <2 x float> poison, <2 x i32> zeroinitializer
  %1477 = fmul reassoc ninf nsz <2 x float> %1468, %1476
  %1478 = fsub reassoc ninf nsz <2 x float> %1474, %1477
  %1479 = fmul reassoc ninf nsz float %1462, %1473
  %1480 = fsub reassoc ninf nsz float %1465, %1479
  store <2 x float> %1478, <2 x float>* %1438, align 4
  store float %1480, float* %1434, align 4
  br label %after_if290

after_if290:                                      ; preds = %for_loop_body281, %true_block288
  %indvars.iv.next3681 = add nsw i64 %indvars.iv3680, 1
  %exitcond3684.not = icmp eq i64 %wide.trip.count3683, %indvars.iv.next3681
  br i1 %exitcond3684.not, label %after_for283.loopexit, label %for_loop_body281

for_loop_body295:                                 ; preds = %for_loop_body295.lr.ph, %after_if304
  %indvars.iv3675 = phi i64 [ %1454, %for_loop_body295.lr.ph ], [ %indvars.iv.next3676, %after_if304 ]
  %1481 = shl i64 %indvars.iv3675, 3
  %scevgep4051 = getelementptr i8, i8* %getch.i434, i64 %1481
  %scevgep40514052 = bitcast i8* %scevgep4051 to i32*
  %scevgep4053 = getelementptr i32, i32* %scevgep40514052, i64 -16384
  %1482 = load i32, i32* %scevgep4053, align 4
  %scevgep4050 = getelementptr i32, i32* %scevgep40514052, i64 -16383
  %1483 = load i32, i32* %scevgep4050, align 4
  %1484 = sext i32 %1482 to i64
  %1485 = shl nsw i64 %1484, 2
  %1486 = getelementptr inbounds i8, i8* %getch.i439, i64 %1485
  %1487 = bitcast i8* %1486 to float*
  %1488 = load float, float* %1487, align 4
  %1489 = sext i32 %1483 to i64
  %1490 = shl nsw i64 %1489, 2
  %1491 = getelementptr inbounds i8, i8* %getch.i439, i64 %1490
  %1492 = bitcast i8* %1491 to float*
  %1493 = load float, float* %1492, align 4
  %1494 = fadd reassoc ninf nsz float %1493, %1488
  %1495 = mul nsw i64 %1484, 12
  %1496 = getelementptr inbounds i8, i8* %48, i64 %1495
  %getch.i437 = getelementptr i8, i8* %1496, i64 8
  %1497 = bitcast i8* %getch.i437 to float*
  %1498 = load float, float* %1497, align 4
  %1499 = mul nsw i64 %1489, 12
  %1500 = getelementptr inbounds i8, i8* %48, i64 %1499
  %getch.i435 = getelementptr i8, i8* %1500, i64 8
  %1501 = bitcast i8* %getch.i435 to float*
  %1502 = load float, float* %1501, align 4
  %1503 = bitcast i8* %1496 to <2 x float>*
  %1504 = load <2 x float>, <2 x float>* %1503, align 4
  %1505 = bitcast i8* %1500 to <2 x float>*
  %1506 = load <2 x float>, <2 x float>* %1505, align 4
  %1507 = fsub reassoc ninf nsz <2 x float> %1504, %1506
  %1508 = fsub reassoc ninf nsz float %1498, %1502
  %1509 = fmul reassoc ninf nsz <2 x float> %1507, %1507
  %1510 = fmul reassoc ninf nsz float %1508, %1508
  %shift3811 = shufflevector <2 x float> %1509, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1511 = fadd reassoc ninf nsz <2 x float> %shift3811, %1509
  %1512 = extractelement <2 x float> %1511, i64 0
  %1513 = fadd reassoc ninf nsz float %1512, %1510
  %1514 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1513)
  %1515 = fcmp reassoc ninf nsz ogt float %1494, 0.000000e+00
  %1516 = fcmp reassoc ninf nsz ogt float %1514, 0x3E112E0BE0000000
  %.0177 = select i1 %1515, i1 %1516, i1 false
  br i1 %.0177, label %true_block302, label %after_if304

after_for297.loopexit:                            ; preds = %after_if304
  br label %after_for297

after_for297:                                     ; preds = %after_for297.loopexit, %after_for283
  %1517 = getelementptr i8, i8* %48, i64 208988
  %1518 = bitcast i8* %1517 to i32*
  %1519 = load i32, i32* %1518, align 4
  %1520 = icmp slt i32 %1452, %1519
  br i1 %1520, label %for_loop_body309.lr.ph, label %after_for311

for_loop_body309.lr.ph:                           ; preds = %after_for297
  %getch.i430 = getelementptr i8, i8* %48, i64 40960
  %getch.i425 = getelementptr i8, i8* %48, i64 143360
  %1521 = sext i32 %1452 to i64
  %wide.trip.count3673 = sext i32 %1519 to i64
  br label %for_loop_body309

true_block302:                                    ; preds = %for_loop_body295
  %1522 = shl i64 %indvars.iv3675, 2
  %scevgep4054 = getelementptr i8, i8* %getch.i434, i64 %1522
  %scevgep40544055 = bitcast i8* %scevgep4054 to float*
  %1523 = load float, float* %scevgep40544055, align 4
  %neg305 = fsub reassoc ninf nsz float %1523, %1514
  %scevgep4058 = getelementptr float, float* %scevgep40544055, i64 8192
  %1524 = load float, float* %scevgep4058, align 4
  %1525 = fmul reassoc ninf nsz float %1524, %44
  %1526 = fadd reassoc ninf nsz float %1525, %1494
  %1527 = fdiv reassoc ninf nsz float %neg305, %1526
  %1528 = fdiv reassoc ninf nsz float %1527, %1514
  %1529 = fmul reassoc ninf nsz float %1528, %1508
  %1530 = fmul reassoc ninf nsz float %1529, %1488
  %1531 = fadd reassoc ninf nsz float %1530, %1498
  store float %1531, float* %1497, align 4
  %1532 = load float, float* %1501, align 4
  %1533 = insertelement <2 x float> poison, float %1528, i64 0
  %1534 = shufflevector <2 x float> %1533, <2 x float> poison, <2 x i32> zeroinitializer
  %1535 = fmul reassoc ninf nsz <2 x float> %1534, %1507
  %1536 = insertelement <2 x float> poison, float %1488, i64 0
  %1537 = shufflevector <2 x float> %1536, <2 x float> poison, <2 x i32> zeroinitializer
  %1538 = fmul reassoc ninf nsz <2 x float> %1535, %1537
  %1539 = fadd reassoc ninf nsz <2 x float> %1538, %1504
  store <2 x float> %1539, <2 x float>* %1503, align 4
  %1540 = load float, float* %1492, align 4
  %1541 = load <2 x float>, <2 x float>* %1505, align 4
  %1542 = insertelement <2 x float> poison, float %1540, i64 0
  %1543 = shufflevector <2 x float> %1542, <2 x float> poison, <2 x i32> zeroinitializer
  %1544 = fmul reassoc ninf nsz <2 x float> %1535, %1543
  %1545 = fsub reassoc ninf nsz <2 x float> %1541, %1544
  %1546 = fmul reassoc ninf nsz float %1529, %1540
  %1547 = fsub reassoc ninf nsz float %1532, %1546
  store <2 x float> %1545, <2 x float>* %1505, align 4
  store float %1547, float* %1501, align 4
  br label %after_if304

after_if304:                                      ; preds = %for_loop_body295, %true_block302
  %indvars.iv.next3676 = add nsw i64 %indvars.iv3675, 1
  %exitcond3679.not = icmp eq i64 %wide.trip.count3678, %indvars.iv.next3676
  br i1 %exitcond3679.not, label %after_for297.loopexit, label %for_loop_body295

for_loop_body309:                                 ; preds = %for_loop_body309.lr.ph, %after_if318
  %indvars.iv3670 = phi i64 [ %1521, %for_loop_body309.lr.ph ], [ %indvars.iv.next3671, %after_if318 ]
  %1548 = shl i64 %indvars.iv3670, 3
  %scevgep4040 = getelementptr i8, i8* %getch.i425, i64 %1548
  %scevgep40404041 = bitcast i8* %scevgep4040 to i32*
  %scevgep4042 = getelementptr i32, i32* %scevgep40404041, i64 -16384
  %1549 = load i32, i32* %scevgep4042, align 4
  %scevgep4039 = getelementptr i32, i32* %scevgep40404041, i64 -16383
  %1550 = load i32, i32* %scevgep4039, align 4
  %1551 = sext i32 %1549 to i64
  %1552 = shl nsw i64 %1551, 2
  %1553 = getelementptr inbounds i8, i8* %getch.i430, i64 %1552
  %1554 = bitcast i8* %1553 to float*
  %1555 = load float, float* %1554, align 4
  %1556 = sext i32 %1550 to i64
  %1557 = shl nsw i64 %1556, 2
  %1558 = getelementptr inbounds i8, i8* %getch.i430, i64 %1557
  %1559 = bitcast i8* %1558 to float*
  %1560 = load float, float* %1559, align 4
  %1561 = fadd reassoc ninf nsz float %1560, %1555
  %1562 = mul nsw i64 %1551, 12
  %1563 = getelementptr inbounds i8, i8* %48, i64 %1562
  %getch.i428 = getelementptr i8, i8* %1563, i64 8
  %1564 = bitcast i8* %getch.i428 to float*
  %1565 = load float, float* %1564, align 4
  %1566 = mul nsw i64 %1556, 12
  %1567 = getelementptr inbounds i8, i8* %48, i64 %1566
  %getch.i426 = getelementptr i8, i8* %1567, i64 8
  %1568 = bitcast i8* %getch.i426 to float*
  %1569 = load float, float* %1568, align 4
  %1570 = bitcast i8* %1563 to <2 x float>*
  %1571 = load <2 x float>, <2 x float>* %1570, align 4
  %1572 = bitcast i8* %1567 to <2 x float>*
  %1573 = load <2 x float>, <2 x float>* %1572, align 4
  %1574 = fsub reassoc ninf nsz <2 x float> %1571, %1573
  %1575 = fsub reassoc ninf nsz float %1565, %1569
  %1576 = fmul reassoc ninf nsz <2 x float> %1574, %1574
  %1577 = fmul reassoc ninf nsz float %1575, %1575
  %shift3812 = shufflevector <2 x float> %1576, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1578 = fadd reassoc ninf nsz <2 x float> %shift3812, %1576
  %1579 = extractelement <2 x float> %1578, i64 0
  %1580 = fadd reassoc ninf nsz float %1579, %1577
  %1581 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1580)
  %1582 = fcmp reassoc ninf nsz ogt float %1561, 0.000000e+00
  %1583 = fcmp reassoc ninf nsz ogt float %1581, 0x3E112E0BE0000000
  %.0175 = select i1 %1582, i1 %1583, i1 false
  br i1 %.0175, label %true_block316, label %after_if318

after_for311.loopexit:                            ; preds = %after_if318
  br label %after_for311

after_for311:                                     ; preds = %after_for311.loopexit, %after_for297
  %1584 = getelementptr i8, i8* %48, i64 208992
  %1585 = bitcast i8* %1584 to i32*
  %1586 = load i32, i32* %1585, align 4
  %1587 = icmp slt i32 %1519, %1586
  br i1 %1587, label %for_loop_body323.lr.ph, label %after_for325

for_loop_body323.lr.ph:                           ; preds = %after_for311
  %getch.i421 = getelementptr i8, i8* %48, i64 40960
  %getch.i416 = getelementptr i8, i8* %48, i64 143360
  %1588 = sext i32 %1519 to i64
  %wide.trip.count3668 = sext i32 %1586 to i64
  br label %for_loop_body323

true_block316:                                    ; preds = %for_loop_body309
  %1589 = shl i64 %indvars.iv3670, 2
  %scevgep4043 = getelementptr i8, i8* %getch.i425, i64 %1589
  %scevgep40434044 = bitcast i8* %scevgep4043 to float*
  %1590 = load float, float* %scevgep40434044, align 4
  %neg319 = fsub reassoc ninf nsz float %1590, %1581
  %scevgep4047 = getelementptr float, float* %scevgep40434044, i64 8192
  %1591 = load float, float* %scevgep4047, align 4
  %1592 = fmul reassoc ninf nsz float %1591, %44
  %1593 = fadd reassoc ninf nsz float %1592, %1561
  %1594 = fdiv reassoc ninf nsz float %neg319, %1593
  %1595 = fdiv reassoc ninf nsz float %1594, %1581
  %1596 = fmul reassoc ninf nsz float %1595, %1575
  %1597 = fmul reassoc ninf nsz float %1596, %1555
  %1598 = fadd reassoc ninf nsz float %1597, %1565
  store float %1598, float* %1564, align 4
  %1599 = load float, float* %1568, align 4
  %1600 = insertelement <2 x float> poison, float %1595, i64 0
  %1601 = shufflevector <2 x float> %1600, <2 x float> poison, <2 x i32> zeroinitializer
  %1602 = fmul reassoc ninf nsz <2 x float> %1601, %1574
  %1603 = insertelement <2 x float> poison, float %1555, i64 0
  %1604 = shufflevector <2 x float> %1603, <2 x float> poison, <2 x i32> zeroinitializer
  %1605 = fmul reassoc ninf nsz <2 x float> %1602, %1604
  %1606 = fadd reassoc ninf nsz <2 x float> %1605, %1571
  store <2 x float> %1606, <2 x float>* %1570, align 4
  %1607 = load float, float* %1559, align 4
  %1608 = load <2 x float>, <2 x float>* %1572, align 4
  %1609 = insertelement <2 x float> poison, float %1607, i64 0
  %1610 = shufflevector <2 x float> %1609, <2 x float> poison, <2 x i32> zeroinitializer
  %1611 = fmul reassoc ninf nsz <2 x float> %1602, %1610
  %1612 = fsub reassoc ninf nsz <2 x float> %1608, %1611
  %1613 = fmul reassoc ninf nsz float %1596, %1607
  %1614 = fsub reassoc ninf nsz float %1599, %1613
  store <2 x float> %1612, <2 x float>* %1572, align 4
  store float %1614, float* %1568, align 4
  br label %after_if318

after_if318:                                      ; preds = %for_loop_body309, %true_block316
  %indvars.iv.next3671 = add nsw i64 %indvars.iv3670, 1
  %exitcond3674.not = icmp eq i64 %wide.trip.count3673, %indvars.iv.next3671
  br i1 %exitcond3674.not, label %after_for311.loopexit, label %for_loop_body309

for_loop_body323:                                 ; preds = %for_loop_body323.lr.ph, %after_if332
  %indvars.iv3665 = phi i64 [ %1588, %for_loop_body323.lr.ph ], [ %indvars.iv.next3666, %after_if332 ]
  %1615 = shl i64 %indvars.iv3665, 3
  %scevgep4029 = getelementptr i8, i8* %getch.i416, i64 %1615
  %scevgep40294030 = bitcast i8* %scevgep4029 to i32*
  %scevgep4031 = getelementptr i32, i32* %scevgep40294030, i64 -16384
  %1616 = load i32, i32* %scevgep4031, align 4
  %scevgep4028 = getelementptr i32, i32* %scevgep40294030, i64 -16383
  %1617 = load i32, i32* %scevgep4028, align 4
  %1618 = sext i32 %1616 to i64
  %1619 = shl nsw i64 %1618, 2
  %1620 = getelementptr inbounds i8, i8* %getch.i421, i64 %1619
  %1621 = bitcast i8* %1620 to float*
  %1622 = load float, float* %1621, align 4
  %1623 = sext i32 %1617 to i64
  %1624 = shl nsw i64 %1623, 2
  %1625 = getelementptr inbounds i8, i8* %getch.i421, i64 %1624
  %1626 = bitcast i8* %1625 to float*
  %1627 = load float, float* %1626, align 4
  %1628 = fadd reassoc ninf nsz float %1627, %1622
  %1629 = mul nsw i64 %1618, 12
  %1630 = getelementptr inbounds i8, i8* %48, i64 %1629
  %getch.i419 = getelementptr i8, i8* %1630, i64 8
  %1631 = bitcast i8* %getch.i419 to float*
  %1632 = load float, float* %1631, align 4
  %1633 = mul nsw i64 %1623, 12
  %1634 = getelementptr inbounds i8, i8* %48, i64 %1633
  %getch.i417 = getelementptr i8, i8* %1634, i64 8
  %1635 = bitcast i8* %getch.i417 to float*
  %1636 = load float, float* %1635, align 4
  %1637 = bitcast i8* %1630 to <2 x float>*
  %1638 = load <2 x float>, <2 x float>* %1637, align 4
  %1639 = bitcast i8* %1634 to <2 x float>*
  %1640 = load <2 x float>, <2 x float>* %1639, align 4
  %1641 = fsub reassoc ninf nsz <2 x float> %1638, %1640
  %1642 = fsub reassoc ninf nsz float %1632, %1636
  %1643 = fmul reassoc ninf nsz <2 x float> %1641, %1641
  %1644 = fmul reassoc ninf nsz float %1642, %1642
  %shift3813 = shufflevector <2 x float> %1643, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1645 = fadd reassoc ninf nsz <2 x float> %shift3813, %1643
  %1646 = extractelement <2 x float> %1645, i64 0
  %1647 = fadd reassoc ninf nsz float %1646, %1644
  %1648 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1647)
  %1649 = fcmp reassoc ninf nsz ogt float %1628, 0.000000e+00
  %1650 = fcmp reassoc ninf nsz ogt float %1648, 0x3E112E0BE0000000
  %.0173 = select i1 %1649, i1 %1650, i1 false
  br i1 %.0173, label %true_block330, label %after_if332

after_for325.loopexit:                            ; preds = %after_if332
  br label %after_for325

after_for325:                                     ; preds = %after_for325.loopexit, %after_for311
  %1651 = getelementptr i8, i8* %48, i64 208996
  %1652 = bitcast i8* %1651 to i32*
  %1653 = load i32, i32* %1652, align 4
  %1654 = icmp slt i32 %1586, %1653
  br i1 %1654, label %for_loop_body337.lr.ph, label %after_for339

for_loop_body337.lr.ph:                           ; preds = %after_for325
  %getch.i412 = getelementptr i8, i8* %48, i64 40960
  %getch.i407 = getelementptr i8, i8* %48, i64 143360
  %1655 = sext i32 %1586 to i64
  %wide.trip.count3663 = sext i32 %1653 to i64
  br label %for_loop_body337

true_block330:                                    ; preds = %for_loop_body323
  %1656 = shl i64 %indvars.iv3665, 2
  %scevgep4032 = getelementptr i8, i8* %getch.i416, i64 %1656
  %scevgep40324033 = bitcast i8* %scevgep4032 to float*
  %1657 = load float, float* %scevgep40324033, align 4
  %neg333 = fsub reassoc ninf nsz float %1657, %1648
  %scevgep4036 = getelementptr float, float* %scevgep40324033, i64 8192
  %1658 = load float, float* %scevgep4036, align 4
  %1659 = fmul reassoc ninf nsz float %1658, %44
  %1660 = fadd reassoc ninf nsz float %1659, %1628
  %1661 = fdiv reassoc ninf nsz float %neg333, %1660
  %1662 = fdiv reassoc ninf nsz float %1661, %1648
  %1663 = fmul reassoc ninf nsz float %1662, %1642
  %1664 = fmul reassoc ninf nsz float %1663, %1622
  %1665 = fadd reassoc ninf nsz float %1664, %1632
  store float %1665, float* %1631, align 4
  %1666 = load float, float* %1635, align 4
  %1667 = insertelement <2 x float> poison, float %1662, i64 0
  %1668 = shufflevector <2 x float> %1667, <2 x float> poison, <2 x i32> zeroinitializer
  %1669 = fmul reassoc ninf nsz <2 x float> %1668, %1641
  %1670 = insertelement <2 x float> poison, float %1622, i64 0
  %1671 = shufflevector <2 x float> %1670, <2 x float> poison, <2 x i32> zeroinitializer
  %1672 = fmul reassoc ninf nsz <2 x float> %1669, %1671
  %1673 = fadd reassoc ninf nsz <2 x float> %1672, %1638
  store <2 x float> %1673, <2 x float>* %1637, align 4
  %1674 = load float, float* %1626, align 4
  %1675 = load <2 x float>, <2 x float>* %1639, align 4
  %1676 = insertelement <2 x float> poison, float %1674, i64 0
  %1677 = shufflevector <2 x float> %1676, <2 x float> poison, <2 x i32> zeroinitializer
  %1678 = fmul reassoc ninf nsz <2 x float> %1669, %1677
  %1679 = fsub reassoc ninf nsz <2 x float> %1675, %1678
  %1680 = fmul reassoc ninf nsz float %1663, %1674
  %1681 = fsub reassoc ninf nsz float %1666, %1680
  store <2 x float> %1679, <2 x float>* %1639, align 4
  store float %1681, float* %1635, align 4
  br label %after_if332

after_if332:                                      ; preds = %for_loop_body323, %true_block330
  %indvars.iv.next3666 = add nsw i64 %indvars.iv3665, 1
  %exitcond3669.not = icmp eq i64 %wide.trip.count3668, %indvars.iv.next3666
  br i1 %exitcond3669.not, label %after_for325.loopexit, label %for_loop_body323

for_loop_body337:                                 ; preds = %for_loop_body337.lr.ph, %after_if346
  %indvars.iv3660 = phi i64 [ %1655, %for_loop_body337.lr.ph ], [ %indvars.iv.next3661, %after_if346 ]
  %1682 = shl i64 %indvars.iv3660, 3
  %scevgep4018 = getelementptr i8, i8* %getch.i407, i64 %1682
  %scevgep40184019 = bitcast i8* %scevgep4018 to i32*
  %scevgep4020 = getelementptr i32, i32* %scevgep40184019, i64 -16384
  %1683 = load i32, i32* %scevgep4020, align 4
  %scevgep4017 = getelementptr i32, i32* %scevgep40184019, i64 -16383
  %1684 = load i32, i32* %scevgep4017, align 4
  %1685 = sext i32 %1683 to i64
  %1686 = shl nsw i64 %1685, 2
  %1687 = getelementptr inbounds i8, i8* %getch.i412, i64 %1686
  %1688 = bitcast i8* %1687 to float*
  %1689 = load float, float* %1688, align 4
  %1690 = sext i32 %1684 to i64
  %1691 = shl nsw i64 %1690, 2
  %1692 = getelementptr inbounds i8, i8* %getch.i412, i64 %1691
  %1693 = bitcast i8* %1692 to float*
  %1694 = load float, float* %1693, align 4
  %1695 = fadd reassoc ninf nsz float %1694, %1689
  %1696 = mul nsw i64 %1685, 12
  %1697 = getelementptr inbounds i8, i8* %48, i64 %1696
  %getch.i410 = getelementptr i8, i8* %1697, i64 8
  %1698 = bitcast i8* %getch.i410 to float*
  %1699 = load float, float* %1698, align 4
  %1700 = mul nsw i64 %1690, 12
  %1701 = getelementptr inbounds i8, i8* %48, i64 %1700
  %getch.i408 = getelementptr i8, i8* %1701, i64 8
  %1702 = bitcast i8* %getch.i408 to float*
  %1703 = load float, float* %1702, align 4
  %1704 = bitcast i8* %1697 to <2 x float>*
  %1705 = load <2 x float>, <2 x float>* %1704, align 4
  %1706 = bitcast i8* %1701 to <2 x float>*
  %1707 = load <2 x float>, <2 x float>* %1706, align 4
  %1708 = fsub reassoc ninf nsz <2 x float> %1705, %1707
  %1709 = fsub reassoc ninf nsz float %1699, %1703
  %1710 = fmul reassoc ninf nsz <2 x float> %1708, %1708
  %1711 = fmul reassoc ninf nsz float %1709, %1709
  %shift3814 = shufflevector <2 x float> %1710, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1712 = fadd reassoc ninf nsz <2 x float> %shift3814, %1710
  %1713 = extractelement <2 x float> %1712, i64 0
  %1714 = fadd reassoc ninf nsz float %1713, %1711
  %1715 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1714)
  %1716 = fcmp reassoc ninf nsz ogt float %1695, 0.000000e+00
  %1717 = fcmp reassoc ninf nsz ogt float %1715, 0x3E112E0BE0000000
  %.0171 = select i1 %1716, i1 %1717, i1 false
  br i1 %.0171, label %true_block344, label %after_if346

after_for339.loopexit:                            ; preds = %after_if346
  br label %after_for339

after_for339:                                     ; preds = %after_for339.loopexit, %after_for325
  %1718 = getelementptr i8, i8* %48, i64 209000
  %1719 = bitcast i8* %1718 to i32*
  %1720 = load i32, i32* %1719, align 4
  %1721 = icmp slt i32 %1653, %1720
  br i1 %1721, label %for_loop_body351.lr.ph, label %after_for353

for_loop_body351.lr.ph:                           ; preds = %after_for339
  %getch.i403 = getelementptr i8, i8* %48, i64 40960
  %getch.i398 = getelementptr i8, i8* %48, i64 143360
  %1722 = sext i32 %1653 to i64
  %wide.trip.count3658 = sext i32 %1720 to i64
  br label %for_loop_body351

true_block344:                                    ; preds = %for_loop_body337
  %1723 = shl i64 %indvars.iv3660, 2
  %scevgep4021 = getelementptr i8, i8* %getch.i407, i64 %1723
  %scevgep40214022 = bitcast i8* %scevgep4021 to float*
  %1724 = load float, float* %scevgep40214022, align 4
  %neg347 = fsub reassoc ninf nsz float %1724, %1715
  %scevgep4025 = getelementptr float, float* %scevgep40214022, i64 8192
  %1725 = load float, float* %scevgep4025, align 4
  %1726 = fmul reassoc ninf nsz float %1725, %44
  %1727 = fadd reassoc ninf nsz float %1726, %1695
  %1728 = fdiv reassoc ninf nsz float %neg347, %1727
  %1729 = fdiv reassoc ninf nsz float %1728, %1715
  %1730 = fmul reassoc ninf nsz float %1729, %1709
  %1731 = fmul reassoc ninf nsz float %1730, %1689
  %1732 = fadd reassoc ninf nsz float %1731, %1699
  store float %1732, float* %1698, align 4
  %1733 = load float, float* %1702, align 4
  %1734 = insertelement <2 x float> poison, float %1729, i64 0
  %1735 = shufflevector <2 x float> %1734, <2 x float> poison, <2 x i32> zeroinitializer
  %1736 = fmul reassoc ninf nsz <2 x float> %1735, %1708
  %1737 = insertelement <2 x float> poison, float %1689, i64 0
  %1738 = shufflevector <2 x float> %1737, <2 x float> poison, <2 x i32> zeroinitializer
  %1739 = fmul reassoc ninf nsz <2 x float> %1736, %1738
  %1740 = fadd reassoc ninf nsz <2 x float> %1739, %1705
  store <2 x float> %1740, <2 x float>* %1704, align 4
  %1741 = load float, float* %1693, align 4
  %1742 = load <2 x float>, <2 x float>* %1706, align 4
  %1743 = insertelement <2 x float> poison, float %1741, i64 0
  %1744 = shufflevector <2 x float> %1743, <2 x float> poison, <2 x i32> zeroinitializer
  %1745 = fmul reassoc ninf nsz <2 x float> %1736, %1744
  %1746 = fsub reassoc ninf nsz <2 x float> %1742, %1745
  %1747 = fmul reassoc ninf nsz float %1730, %1741
  %1748 = fsub reassoc ninf nsz float %1733, %1747
  store <2 x float> %1746, <2 x float>* %1706, align 4
  store float %1748, float* %1702, align 4
  br label %after_if346

after_if346:                                      ; preds = %for_loop_body337, %true_block344
  %indvars.iv.next3661 = add nsw i64 %indvars.iv3660, 1
  %exitcond3664.not = icmp eq i64 %wide.trip.count3663, %indvars.iv.next3661
  br i1 %exitcond3664.not, label %after_for339.loopexit, label %for_loop_body337

for_loop_body351:                                 ; preds = %for_loop_body351.lr.ph, %after_if360
  %indvars.iv3655 = phi i64 [ %1722, %for_loop_body351.lr.ph ], [ %indvars.iv.next3656, %after_if360 ]
  %1749 = shl i64 %indvars.iv3655, 3
  %scevgep4007 = getelementptr i8, i8* %getch.i398, i64 %1749
  %scevgep40074008 = bitcast i8* %scevgep4007 to i32*
  %scevgep4009 = getelementptr i32, i32* %scevgep40074008, i64 -16384
  %1750 = load i32, i32* %scevgep4009, align 4
  %scevgep4006 = getelementptr i32, i32* %scevgep40074008, i64 -16383
  %1751 = load i32, i32* %scevgep4006, align 4
  %1752 = sext i32 %1750 to i64
  %1753 = shl nsw i64 %1752, 2
  %1754 = getelementptr inbounds i8, i8* %getch.i403, i64 %1753
  %1755 = bitcast i8* %1754 to float*
  %1756 = load float, float* %1755, align 4
  %1757 = sext i32 %1751 to i64
  %1758 = shl nsw i64 %1757, 2
  %1759 = getelementptr inbounds i8, i8* %getch.i403, i64 %1758
  %1760 = bitcast i8* %1759 to float*
  %1761 = load float, float* %1760, align 4
  %1762 = fadd reassoc ninf nsz float %1761, %1756
  %1763 = mul nsw i64 %1752, 12
  %1764 = getelementptr inbounds i8, i8* %48, i64 %1763
  %getch.i401 = getelementptr i8, i8* %1764, i64 8
  %1765 = bitcast i8* %getch.i401 to float*
  %1766 = load float, float* %1765, align 4
  %1767 = mul nsw i64 %1757, 12
  %1768 = getelementptr inbounds i8, i8* %48, i64 %1767
  %getch.i399 = getelementptr i8, i8* %1768, i64 8
  %1769 = bitcast i8* %getch.i399 to float*
  %1770 = load float, float* %1769, align 4
  %1771 = bitcast i8* %1764 to <2 x float>*
  %1772 = load <2 x float>, <2 x float>* %1771, align 4
  %1773 = bitcast i8* %1768 to <2 x float>*
  %1774 = load <2 x float>, <2 x float>* %1773, align 4
  %1775 = fsub reassoc ninf nsz <2 x float> %1772, %1774
  %1776 = fsub reassoc ninf nsz float %1766, %1770
  %1777 = fmul reassoc ninf nsz <2 x float> %1775, %1775
  %1778 = fmul reassoc ninf nsz float %1776, %1776
  %shift3815 = shufflevector <2 x float> %1777, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1779 = fadd reassoc ninf nsz <2 x float> %shift3815, %1777
  %1780 = extractelement <2 x float> %1779, i64 0
  %1781 = fadd reassoc ninf nsz float %1780, %1778
  %1782 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1781)
  %1783 = fcmp reassoc ninf nsz ogt float %1762, 0.000000e+00
  %1784 = fcmp reassoc ninf nsz ogt float %1782, 0x3E112E0BE0000000
  %.0169 = select i1 %1783, i1 %1784, i1 false
  br i1 %.0169, label %true_block358, label %after_if360

after_for353.loopexit:                            ; preds = %after_if360
  br label %after_for353

after_for353:                                     ; preds = %after_for353.loopexit, %after_for339
  %1785 = getelementptr i8, i8* %48, i64 209004
  %1786 = bitcast i8* %1785 to i32*
  %1787 = load i32, i32* %1786, align 4
  %1788 = icmp slt i32 %1720, %1787
  br i1 %1788, label %for_loop_body365.lr.ph, label %after_for367

for_loop_body365.lr.ph:                           ; preds = %after_for353
  %getch.i394 = getelementptr i8, i8* %48, i64 40960
  %getch.i389 = getelementptr i8, i8* %48, i64 143360
  %1789 = sext i32 %1720 to i64
  %wide.trip.count3653 = sext i32 %1787 to i64
  br label %for_loop_body365

true_block358:                                    ; preds = %for_loop_body351
  %1790 = shl i64 %indvars.iv3655, 2
  %scevgep4010 = getelementptr i8, i8* %getch.i398, i64 %1790
  %scevgep40104011 = bitcast i8* %scevgep4010 to float*
  %1791 = load float, float* %scevgep40104011, align 4
  %neg361 = fsub reassoc ninf nsz float %1791, %1782
  %scevgep4014 = getelementptr float, float* %scevgep40104011, i64 8192
  %1792 = load float, float* %scevgep4014, align 4
  %1793 = fmul reassoc ninf nsz float %1792, %44
  %1794 = fadd reassoc ninf nsz float %1793, %1762
  %1795 = fdiv reassoc ninf nsz float %neg361, %1794
  %1796 = fdiv reassoc ninf nsz float %1795, %1782
  %1797 = fmul reassoc ninf nsz float %1796, %1776
  %1798 = fmul reassoc ninf nsz float %1797, %1756
  %1799 = fadd reassoc ninf nsz float %1798, %1766
  store float %1799, float* %1765, align 4
  %1800 = load float, float* %1769, align 4
  %1801 = insertelement <2 x float> poison, float %1796, i64 0
  %1802 = shufflevector <2 x float> %1801, <2 x float> poison, <2 x i32> zeroinitializer
  %1803 = fmul reassoc ninf nsz <2 x float> %1802, %1775
  %1804 = insertelement <2 x float> poison, float %1756, i64 0
  %1805 = shufflevector <2 x float> %1804, <2 x float> poison, <2 x i32> zeroinitializer
  %1806 = fmul reassoc ninf nsz <2 x float> %1803, %1805
  %1807 = fadd reassoc ninf nsz <2 x float> %1806, %1772
  store <2 x float> %1807, <2 x float>* %1771, align 4
  %1808 = load float, float* %1760, align 4
  %1809 = load <2 x float>, <2 x float>* %1773, align 4
  %1810 = insertelement <2 x float> poison, float %1808, i64 0
  %1811 = shufflevector <2 x float> %1810, <2 x float> poison, <2 x i32> zeroinitializer
  %1812 = fmul reassoc ninf nsz <2 x float> %1803, %1811
  %1813 = fsub reassoc ninf nsz <2 x float> %1809, %1812
  %1814 = fmul reassoc ninf nsz float %1797, %1808
  %1815 = fsub reassoc ninf nsz float %1800, %1814
  store <2 x float> %1813, <2 x float>* %1773, align 4
  store float %1815, float* %1769, align 4
  br label %after_if360

after_if360:                                      ; preds = %for_loop_body351, %true_block358
  %indvars.iv.next3656 = add nsw i64 %indvars.iv3655, 1
  %exitcond3659.not = icmp eq i64 %wide.trip.count3658, %indvars.iv.next3656
  br i1 %exitcond3659.not, label %after_for353.loopexit, label %for_loop_body351

for_loop_body365:                                 ; preds = %for_loop_body365.lr.ph, %after_if374
  %indvars.iv3650 = phi i64 [ %1789, %for_loop_body365.lr.ph ], [ %indvars.iv.next3651, %after_if374 ]
  %1816 = shl i64 %indvars.iv3650, 3
  %scevgep3996 = getelementptr i8, i8* %getch.i389, i64 %1816
  %scevgep39963997 = bitcast i8* %scevgep3996 to i32*
  %scevgep3998 = getelementptr i32, i32* %scevgep39963997, i64 -16384
  %1817 = load i32, i32* %scevgep3998, align 4
  %scevgep3995 = getelementptr i32, i32* %scevgep39963997, i64 -16383
  %1818 = load i32, i32* %scevgep3995, align 4
  %1819 = sext i32 %1817 to i64
  %1820 = shl nsw i64 %1819, 2
  %1821 = getelementptr inbounds i8, i8* %getch.i394, i64 %1820
  %1822 = bitcast i8* %1821 to float*
  %1823 = load float, float* %1822, align 4
  %1824 = sext i32 %1818 to i64
  %1825 = shl nsw i64 %1824, 2
  %1826 = getelementptr inbounds i8, i8* %getch.i394, i64 %1825
  %1827 = bitcast i8* %1826 to float*
  %1828 = load float, float* %1827, align 4
  %1829 = fadd reassoc ninf nsz float %1828, %1823
  %1830 = mul nsw i64 %1819, 12
  %1831 = getelementptr inbounds i8, i8* %48, i64 %1830
  %getch.i392 = getelementptr i8, i8* %1831, i64 8
  %1832 = bitcast i8* %getch.i392 to float*
  %1833 = load float, float* %1832, align 4
  %1834 = mul nsw i64 %1824, 12
  %1835 = getelementptr inbounds i8, i8* %48, i64 %1834
  %getch.i390 = getelementptr i8, i8* %1835, i64 8
  %1836 = bitcast i8* %getch.i390 to float*
  %1837 = load float, float* %1836, align 4
  %1838 = bitcast i8* %1831 to <2 x float>*
  %1839 = load <2 x float>, <2 x float>* %1838, align 4
  %1840 = bitcast i8* %1835 to <2 x float>*
  %1841 = load <2 x float>, <2 x float>* %1840, align 4
  %1842 = fsub reassoc ninf nsz <2 x float> %1839, %1841
  %1843 = fsub reassoc ninf nsz float %1833, %1837
  %1844 = fmul reassoc ninf nsz <2 x float> %1842, %1842
  %1845 = fmul reassoc ninf nsz float %1843, %1843
  %shift3816 = shufflevector <2 x float> %1844, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1846 = fadd reassoc ninf nsz <2 x float> %shift3816, %1844
  %1847 = extractelement <2 x float> %1846, i64 0
  %1848 = fadd reassoc ninf nsz float %1847, %1845
  %1849 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1848)
  %1850 = fcmp reassoc ninf nsz ogt float %1829, 0.000000e+00
  %1851 = fcmp reassoc ninf nsz ogt float %1849, 0x3E112E0BE0000000
  %.0167 = select i1 %1850, i1 %1851, i1 false
  br i1 %.0167, label %true_block372, label %after_if374

after_for367.loopexit:                            ; preds = %after_if374
  br label %after_for367

after_for367:                                     ; preds = %after_for367.loopexit, %after_for353
  %1852 = getelementptr i8, i8* %48, i64 209008
  %1853 = bitcast i8* %1852 to i32*
  %1854 = load i32, i32* %1853, align 4
  %1855 = icmp slt i32 %1787, %1854
  br i1 %1855, label %for_loop_body379.lr.ph, label %after_for381

for_loop_body379.lr.ph:                           ; preds = %after_for367
  %getch.i385 = getelementptr i8, i8* %48, i64 40960
  %getch.i380 = getelementptr i8, i8* %48, i64 143360
  %1856 = sext i32 %1787 to i64
  %wide.trip.count3648 = sext i32 %1854 to i64
  br label %for_loop_body379

true_block372:                                    ; preds = %for_loop_body365
  %1857 = shl i64 %indvars.iv3650, 2
  %scevgep3999 = getelementptr i8, i8* %getch.i389, i64 %1857
  %scevgep39994000 = bitcast i8* %scevgep3999 to float*
  %1858 = load float, float* %scevgep39994000, align 4
  %neg375 = fsub reassoc ninf nsz float %1858, %1849
  %scevgep4003 = getelementptr float, float* %scevgep39994000, i64 8192
  %1859 = load float, float* %scevgep4003, align 4
  %1860 = fmul reassoc ninf nsz float %1859, %44
  %1861 = fadd reassoc ninf nsz float %1860, %1829
  %1862 = fdiv reassoc ninf nsz float %neg375, %1861
  %1863 = fdiv reassoc ninf nsz float %1862, %1849
  %1864 = fmul reassoc ninf nsz float %1863, %1843
  %1865 = fmul reassoc ninf nsz float %1864, %1823
  %1866 = fadd reassoc ninf nsz float %1865, %1833
  store float %1866, float* %1832, align 4
  %1867 = load float, float* %1836, align 4
  %1868 = insertelement <2 x float> poison, float %1863, i64 0
  %1869 = shufflevector <2 x float> %1868, <2 x float> poison, <2 x i32> zeroinitializer
  %1870 = fmul reassoc ninf nsz <2 x float> %1869, %1842
  %1871 = insertelement <2 x float> poison, float %1823, i64 0
  %1872 = shufflevector <2 x float> %1871, <2 x float> poison, <2 x i32> zeroinitializer
  %1873 = fmul reassoc ninf nsz <2 x float> %1870, %1872
  %1874 = fadd reassoc ninf nsz <2 x float> %1873, %1839
  store <2 x float> %1874, <2 x float>* %1838, align 4
  %1875 = load float, float* %1827, align 4
  %1876 = load <2 x float>, <2 x float>* %1840, align 4
  %1877 = insertelement <2 x float> poison, float %1875, i64 0
  %1878 = shufflevector <2 x float> %1877, <2 x float> poison, <2 x i32> zeroinitializer
  %1879 = fmul reassoc ninf nsz <2 x float> %1870, %1878
  %1880 = fsub reassoc ninf nsz <2 x float> %1876, %1879
  %1881 = fmul reassoc ninf nsz float %1864, %1875
  %1882 = fsub reassoc ninf nsz float %1867, %1881
  store <2 x float> %1880, <2 x float>* %1840, align 4
  store float %1882, float* %1836, align 4
  br label %after_if374

after_if374:                                      ; preds = %for_loop_body365, %true_block372
  %indvars.iv.next3651 = add nsw i64 %indvars.iv3650, 1
  %exitcond3654.not = icmp eq i64 %wide.trip.count3653, %indvars.iv.next3651
  br i1 %exitcond3654.not, label %after_for367.loopexit, label %for_loop_body365

for_loop_body379:                                 ; preds = %for_loop_body379.lr.ph, %after_if388
  %indvars.iv3645 = phi i64 [ %1856, %for_loop_body379.lr.ph ], [ %indvars.iv.next3646, %after_if388 ]
  %1883 = shl i64 %indvars.iv3645, 3
  %scevgep3985 = getelementptr i8, i8* %getch.i380, i64 %1883
  %scevgep39853986 = bitcast i8* %scevgep3985 to i32*
  %scevgep3987 = getelementptr i32, i32* %scevgep39853986, i64 -16384
  %1884 = load i32, i32* %scevgep3987, align 4
  %scevgep3984 = getelementptr i32, i32* %scevgep39853986, i64 -16383
  %1885 = load i32, i32* %scevgep3984, align 4
  %1886 = sext i32 %1884 to i64
  %1887 = shl nsw i64 %1886, 2
  %1888 = getelementptr inbounds i8, i8* %getch.i385, i64 %1887
  %1889 = bitcast i8* %1888 to float*
  %1890 = load float, float* %1889, align 4
  %1891 = sext i32 %1885 to i64
  %1892 = shl nsw i64 %1891, 2
  %1893 = getelementptr inbounds i8, i8* %getch.i385, i64 %1892
  %1894 = bitcast i8* %1893 to float*
  %1895 = load float, float* %1894, align 4
  %1896 = fadd reassoc ninf nsz float %1895, %1890
  %1897 = mul nsw i64 %1886, 12
  %1898 = getelementptr inbounds i8, i8* %48, i64 %1897
  %getch.i383 = getelementptr i8, i8* %1898, i64 8
  %1899 = bitcast i8* %getch.i383 to float*
  %1900 = load float, float* %1899, align 4
  %1901 = mul nsw i64 %1891, 12
  %1902 = getelementptr inbounds i8, i8* %48, i64 %1901
  %getch.i381 = getelementptr i8, i8* %1902, i64 8
  %1903 = bitcast i8* %getch.i381 to float*
  %1904 = load float, float* %1903, align 4
  %1905 = bitcast i8* %1898 to <2 x float>*
  %1906 = load <2 x float>, <2 x float>* %1905, align 4
  %1907 = bitcast i8* %1902 to <2 x float>*
  %1908 = load <2 x float>, <2 x float>* %1907, align 4
  %1909 = fsub reassoc ninf nsz <2 x float> %1906, %1908
  %1910 = fsub reassoc ninf nsz float %1900, %1904
  %1911 = fmul reassoc ninf nsz <2 x float> %1909, %1909
  %1912 = fmul reassoc ninf nsz float %1910, %1910
  %shift3817 = shufflevector <2 x float> %1911, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1913 = fadd reassoc ninf nsz <2 x float> %shift3817, %1911
  %1914 = extractelement <2 x float> %1913, i64 0
  %1915 = fadd reassoc ninf nsz float %1914, %1912
  %1916 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1915)
  %1917 = fcmp reassoc ninf nsz ogt float %1896, 0.000000e+00
  %1918 = fcmp reassoc ninf nsz ogt float %1916, 0x3E112E0BE0000000
  %.0165 = select i1 %1917, i1 %1918, i1 false
  br i1 %.0165, label %true_block386, label %after_if388

after_for381.loopexit:                            ; preds = %after_if388
  br label %after_for381

after_for381:                                     ; preds = %after_for381.loopexit, %after_for367
  %1919 = getelementptr i8, i8* %48, i64 209012
  %1920 = bitcast i8* %1919 to i32*
  %1921 = load i32, i32* %1920, align 4
  %1922 = icmp slt i32 %1854, %1921
  br i1 %1922, label %for_loop_body393.lr.ph, label %after_for395

for_loop_body393.lr.ph:                           ; preds = %after_for381
  %getch.i376 = getelementptr i8, i8* %48, i64 40960
  %getch.i371 = getelementptr i8, i8* %48, i64 143360
  %1923 = sext i32 %1854 to i64
  %wide.trip.count3643 = sext i32 %1921 to i64
  br label %for_loop_body393

true_block386:                                    ; preds = %for_loop_body379
  %1924 = shl i64 %indvars.iv3645, 2
  %scevgep3988 = getelementptr i8, i8* %getch.i380, i64 %1924
  %scevgep39883989 = bitcast i8* %scevgep3988 to float*
  %1925 = load float, float* %scevgep39883989, align 4
  %neg389 = fsub reassoc ninf nsz float %1925, %1916
  %scevgep3992 = getelementptr float, float* %scevgep39883989, i64 8192
  %1926 = load float, float* %scevgep3992, align 4
  %1927 = fmul reassoc ninf nsz float %1926, %44
  %1928 = fadd reassoc ninf nsz float %1927, %1896
  %1929 = fdiv reassoc ninf nsz float %neg389, %1928
  %1930 = fdiv reassoc ninf nsz float %1929, %1916
  %1931 = fmul reassoc ninf nsz float %1930, %1910
  %1932 = fmul reassoc ninf nsz float %1931, %1890
  %1933 = fadd reassoc ninf nsz float %1932, %1900
  store float %1933, float* %1899, align 4
  %1934 = load float, float* %1903, align 4
  %1935 = insertelement <2 x float> poison, float %1930, i64 0
  %1936 = shufflevector <2 x float> %1935, <2 x float> poison, <2 x i32> zeroinitializer
  %1937 = fmul reassoc ninf nsz <2 x float> %1936, %1909
  %1938 = insertelement <2 x float> poison, float %1890, i64 0
  %1939 = shufflevector <2 x float> %1938, <2 x float> poison, <2 x i32> zeroinitializer
  %1940 = fmul reassoc ninf nsz <2 x float> %1937, %1939
  %1941 = fadd reassoc ninf nsz <2 x float> %1940, %1906
  store <2 x float> %1941, <2 x float>* %1905, align 4
  %1942 = load float, float* %1894, align 4
  %1943 = load <2 x float>, <2 x float>* %1907, align 4
  %1944 = insertelement <2 x float> poison, float %1942, i64 0
  %1945 = shufflevector <2 x float> %1944, <2 x float> poison, <2 x i32> zeroinitializer
  %1946 = fmul reassoc ninf nsz <2 x float> %1937, %1945
  %1947 = fsub reassoc ninf nsz <2 x float> %1943, %1946
  %1948 = fmul reassoc ninf nsz float %1931, %1942
  %1949 = fsub reassoc ninf nsz float %1934, %1948
  store <2 x float> %1947, <2 x float>* %1907, align 4
  store float %1949, float* %1903, align 4
  br label %after_if388

after_if388:                                      ; preds = %for_loop_body379, %true_block386
  %indvars.iv.next3646 = add nsw i64 %indvars.iv3645, 1
  %exitcond3649.not = icmp eq i64 %wide.trip.count3648, %indvars.iv.next3646
  br i1 %exitcond3649.not, label %after_for381.loopexit, label %for_loop_body379

for_loop_body393:                                 ; preds = %for_loop_body393.lr.ph, %after_if402
  %indvars.iv3640 = phi i64 [ %1923, %for_loop_body393.lr.ph ], [ %indvars.iv.next3641, %after_if402 ]
  %1950 = shl i64 %indvars.iv3640, 3
  %scevgep3974 = getelementptr i8, i8* %getch.i371, i64 %1950
  %scevgep39743975 = bitcast i8* %scevgep3974 to i32*
  %scevgep3976 = getelementptr i32, i32* %scevgep39743975, i64 -16384
  %1951 = load i32, i32* %scevgep3976, align 4
  %scevgep3973 = getelementptr i32, i32* %scevgep39743975, i64 -16383
  %1952 = load i32, i32* %scevgep3973, align 4
  %1953 = sext i32 %1951 to i64
  %1954 = shl nsw i64 %1953, 2
  %1955 = getelementptr inbounds i8, i8* %getch.i376, i64 %1954
  %1956 = bitcast i8* %1955 to float*
  %1957 = load float, float* %1956, align 4
  %1958 = sext i32 %1952 to i64
  %1959 = shl nsw i64 %1958, 2
  %1960 = getelementptr inbounds i8, i8* %getch.i376, i64 %1959
  %1961 = bitcast i8* %1960 to float*
  %1962 = load float, float* %1961, align 4
  %1963 = fadd reassoc ninf nsz float %1962, %1957
  %1964 = mul nsw i64 %1953, 12
  %1965 = getelementptr inbounds i8, i8* %48, i64 %1964
  %getch.i374 = getelementptr i8, i8* %1965, i64 8
  %1966 = bitcast i8* %getch.i374 to float*
  %1967 = load float, float* %1966, align 4
  %1968 = mul nsw i64 %1958, 12
  %1969 = getelementptr inbounds i8, i8* %48, i64 %1968
  %getch.i372 = getelementptr i8, i8* %1969, i64 8
  %1970 = bitcast i8* %getch.i372 to float*
  %1971 = load float, float* %1970, align 4
  %1972 = bitcast i8* %1965 to <2 x float>*
  %1973 = load <2 x float>, <2 x float>* %1972, align 4
  %1974 = bitcast i8* %1969 to <2 x float>*
  %1975 = load <2 x float>, <2 x float>* %1974, align 4
  %1976 = fsub reassoc ninf nsz <2 x float> %1973, %1975
  %1977 = fsub reassoc ninf nsz float %1967, %1971
  %1978 = fmul reassoc ninf nsz <2 x float> %1976, %1976
  %1979 = fmul reassoc ninf nsz float %1977, %1977
  %shift3818 = shufflevector <2 x float> %1978, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %1980 = fadd reassoc ninf nsz <2 x float> %shift3818, %1978
  %1981 = extractelement <2 x float> %1980, i64 0
  %1982 = fadd reassoc ninf nsz float %1981, %1979
  %1983 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %1982)
  %1984 = fcmp reassoc ninf nsz ogt float %1963, 0.000000e+00
  %1985 = fcmp reassoc ninf nsz ogt float %1983, 0x3E112E0BE0000000
  %.0163 = select i1 %1984, i1 %1985, i1 false
  br i1 %.0163, label %true_block400, label %after_if402

after_for395.loopexit:                            ; preds = %after_if402
  br label %after_for395

after_for395:                                     ; preds = %after_for395.loopexit, %after_for381
  %1986 = getelementptr i8, i8* %48, i64 209016
  %1987 = bitcast i8* %1986 to i32*
  %1988 = load i32, i32* %1987, align 4
  %1989 = icmp slt i32 %1921, %1988
  br i1 %1989, label %for_loop_body407.lr.ph, label %after_for409

for_loop_body407.lr.ph:                           ; preds = %after_for395
  %getch.i367 = getelementptr i8, i8* %48, i64 40960
  %getch.i362 = getelementptr i8, i8* %48, i64 143360
  %1990 = sext i32 %1921 to i64
  %wide.trip.count3638 = sext i32 %1988 to i64
  br label %for_loop_body407

true_block400:                                    ; preds = %for_loop_body393
  %1991 = shl i64 %indvars.iv3640, 2
  %scevgep3977 = getelementptr i8, i8* %getch.i371, i64 %1991
  %scevgep39773978 = bitcast i8* %scevgep3977 to float*
  %1992 = load float, float* %scevgep39773978, align 4
  %neg403 = fsub reassoc ninf nsz float %1992, %1983
  %scevgep3981 = getelementptr float, float* %scevgep39773978, i64 8192
  %1993 = load float, float* %scevgep3981, align 4
  %1994 = fmul reassoc ninf nsz float %1993, %44
  %1995 = fadd reassoc ninf nsz float %1994, %1963
  %1996 = fdiv reassoc ninf nsz float %neg403, %1995
  %1997 = fdiv reassoc ninf nsz float %1996, %1983
  %1998 = fmul reassoc ninf nsz float %1997, %1977
  %1999 = fmul reassoc ninf nsz float %1998, %1957
  %2000 = fadd reassoc ninf nsz float %1999, %1967
  store float %2000, float* %1966, align 4
  %2001 = load float, float* %1970, align 4
  %2002 = insertelement <2 x float> poison, float %1997, i64 0
  %2003 = shufflevector <2 x float> %2002, <2 x float> poison, <2 x i32> zeroinitializer
  %2004 = fmul reassoc ninf nsz <2 x float> %2003, %1976
  %2005 = insertelement <2 x float> poison, float %1957, i64 0
  %2006 = shufflevector <2 x float> %2005, <2 x float> poison, <2 x i32> zeroinitializer
  %2007 = fmul reassoc ninf nsz <2 x float> %2004, %2006
  %2008 = fadd reassoc ninf nsz <2 x float> %2007, %1973
  store <2 x float> %2008, <2 x float>* %1972, align 4
  %2009 = load float, float* %1961, align 4
  %2010 = load <2 x float>, <2 x float>* %1974, align 4
  %2011 = insertelement <2 x float> poison, float %2009, i64 0
  %2012 = shufflevector <2 x float> %2011, <2 x float> poison, <2 x i32> zeroinitializer
  %2013 = fmul reassoc ninf nsz <2 x float> %2004, %2012
  %2014 = fsub reassoc ninf nsz <2 x float> %2010, %2013
  %2015 = fmul reassoc ninf nsz float %1998, %2009
  %2016 = fsub reassoc ninf nsz float %2001, %2015
  store <2 x float> %2014, <2 x float>* %1974, align 4
  store float %2016, float* %1970, align 4
  br label %after_if402

after_if402:                                      ; preds = %for_loop_body393, %true_block400
  %indvars.iv.next3641 = add nsw i64 %indvars.iv3640, 1
  %exitcond3644.not = icmp eq i64 %wide.trip.count3643, %indvars.iv.next3641
  br i1 %exitcond3644.not, label %after_for395.loopexit, label %for_loop_body393

for_loop_body407:                                 ; preds = %for_loop_body407.lr.ph, %after_if416
  %indvars.iv3635 = phi i64 [ %1990, %for_loop_body407.lr.ph ], [ %indvars.iv.next3636, %after_if416 ]
  %2017 = shl i64 %indvars.iv3635, 3
  %scevgep3963 = getelementptr i8, i8* %getch.i362, i64 %2017
  %scevgep39633964 = bitcast i8* %scevgep3963 to i32*
  %scevgep3965 = getelementptr i32, i32* %scevgep39633964, i64 -16384
  %2018 = load i32, i32* %scevgep3965, align 4
  %scevgep3962 = getelementptr i32, i32* %scevgep39633964, i64 -16383
  %2019 = load i32, i32* %scevgep3962, align 4
  %2020 = sext i32 %2018 to i64
  %2021 = shl nsw i64 %2020, 2
  %2022 = getelementptr inbounds i8, i8* %getch.i367, i64 %2021
  %2023 = bitcast i8* %2022 to float*
  %2024 = load float, float* %2023, align 4
  %2025 = sext i32 %2019 to i64
  %2026 = shl nsw i64 %2025, 2
  %2027 = getelementptr inbounds i8, i8* %getch.i367, i64 %2026
  %2028 = bitcast i8* %2027 to float*
  %2029 = load float, float* %2028, align 4
  %2030 = fadd reassoc ninf nsz float %2029, %2024
  %2031 = mul nsw i64 %2020, 12
  %2032 = getelementptr inbounds i8, i8* %48, i64 %2031
  %getch.i365 = getelementptr i8, i8* %2032, i64 8
  %2033 = bitcast i8* %getch.i365 to float*
  %2034 = load float, float* %2033, align 4
  %2035 = mul nsw i64 %2025, 12
  %2036 = getelementptr inbounds i8, i8* %48, i64 %2035
  %getch.i363 = getelementptr i8, i8* %2036, i64 8
  %2037 = bitcast i8* %getch.i363 to float*
  %2038 = load float, float* %2037, align 4
  %2039 = bitcast i8* %2032 to <2 x float>*
  %2040 = load <2 x float>, <2 x float>* %2039, align 4
  %2041 = bitcast i8* %2036 to <2 x float>*
  %2042 = load <2 x float>, <2 x float>* %2041, align 4
  %2043 = fsub reassoc ninf nsz <2 x float> %2040, %2042
  %2044 = fsub reassoc ninf nsz float %2034, %2038
  %2045 = fmul reassoc ninf nsz <2 x float> %2043, %2043
  %2046 = fmul reassoc ninf nsz float %2044, %2044
  %shift3819 = shufflevector <2 x float> %2045, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2047 = fadd reassoc ninf nsz <2 x float> %shift3819, %2045
  %2048 = extractelement <2 x float> %2047, i64 0
  %2049 = fadd reassoc ninf nsz float %2048, %2046
  %2050 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %2049)
  %2051 = fcmp reassoc ninf nsz ogt float %2030, 0.000000e+00
  %2052 = fcmp reassoc ninf nsz ogt float %2050, 0x3E112E0BE0000000
  %.0161 = select i1 %2051, i1 %2052, i1 false
  br i1 %.0161, label %true_block414, label %after_if416

after_for409.loopexit:                            ; preds = %after_if416
  br label %after_for409

after_for409:                                     ; preds = %after_for409.loopexit, %after_for395
  %2053 = getelementptr i8, i8* %48, i64 209020
  %2054 = bitcast i8* %2053 to i32*
  %2055 = load i32, i32* %2054, align 4
  %2056 = icmp slt i32 %1988, %2055
  br i1 %2056, label %for_loop_body421.lr.ph, label %after_for423

for_loop_body421.lr.ph:                           ; preds = %after_for409
  %getch.i358 = getelementptr i8, i8* %48, i64 40960
  %getch.i353 = getelementptr i8, i8* %48, i64 143360
  %2057 = sext i32 %1988 to i64
  %wide.trip.count3633 = sext i32 %2055 to i64
  br label %for_loop_body421

true_block414:                                    ; preds = %for_loop_body407
  %2058 = shl i64 %indvars.iv3635, 2
  %scevgep3966 = getelementptr i8, i8* %getch.i362, i64 %2058
  %scevgep39663967 = bitcast i8* %scevgep3966 to float*
  %2059 = load float, float* %scevgep39663967, align 4
  %neg417 = fsub reassoc ninf nsz float %2059, %2050
  %scevgep3970 = getelementptr float, float* %scevgep39663967, i64 8192
  %2060 = load float, float* %scevgep3970, align 4
  %2061 = fmul reassoc ninf nsz float %2060, %44
  %2062 = fadd reassoc ninf nsz float %2061, %2030
  %2063 = fdiv reassoc ninf nsz float %neg417, %2062
  %2064 = fdiv reassoc ninf nsz float %2063, %2050
  %2065 = fmul reassoc ninf nsz float %2064, %2044
  %2066 = fmul reassoc ninf nsz float %2065, %2024
  %2067 = fadd reassoc ninf nsz float %2066, %2034
  store float %2067, float* %2033, align 4
  %2068 = load float, float* %2037, align 4
  %2069 = insertelement <2 x float> poison, float %2064, i64 0
  %2070 = shufflevector <2 x float> %2069, <2 x float> poison, <2 x i32> zeroinitializer
  %2071 = fmul reassoc ninf nsz <2 x float> %2070, %2043
  %2072 = insertelement <2 x float> poison, float %2024, i64 0
  %2073 = shufflevector <2 x float> %2072, <2 x float> poison, <2 x i32> zeroinitializer
  %2074 = fmul reassoc ninf nsz <2 x float> %2071, %2073
  %2075 = fadd reassoc ninf nsz <2 x float> %2074, %2040
  store <2 x float> %2075, <2 x float>* %2039, align 4
  %2076 = load float, float* %2028, align 4
  %2077 = load <2 x float>, <2 x float>* %2041, align 4
  %2078 = insertelement <2 x float> poison, float %2076, i64 0
  %2079 = shufflevector <2 x float> %2078, <2 x float> poison, <2 x i32> zeroinitializer
  %2080 = fmul reassoc ninf nsz <2 x float> %2071, %2079
  %2081 = fsub reassoc ninf nsz <2 x float> %2077, %2080
  %2082 = fmul reassoc ninf nsz float %2065, %2076
  %2083 = fsub reassoc ninf nsz float %2068, %2082
  store <2 x float> %2081, <2 x float>* %2041, align 4
  store float %2083, float* %2037, align 4
  br label %after_if416

after_if416:                                      ; preds = %for_loop_body407, %true_block414
  %indvars.iv.next3636 = add nsw i64 %indvars.iv3635, 1
  %exitcond3639.not = icmp eq i64 %wide.trip.count3638, %indvars.iv.next3636
  br i1 %exitcond3639.not, label %after_for409.loopexit, label %for_loop_body407

for_loop_body421:                                 ; preds = %for_loop_body421.lr.ph, %after_if430
  %indvars.iv3630 = phi i64 [ %2057, %for_loop_body421.lr.ph ], [ %indvars.iv.next3631, %after_if430 ]
  %2084 = shl i64 %indvars.iv3630, 3
  %scevgep3952 = getelementptr i8, i8* %getch.i353, i64 %2084
  %scevgep39523953 = bitcast i8* %scevgep3952 to i32*
  %scevgep3954 = getelementptr i32, i32* %scevgep39523953, i64 -16384
  %2085 = load i32, i32* %scevgep3954, align 4
  %scevgep3951 = getelementptr i32, i32* %scevgep39523953, i64 -16383
  %2086 = load i32, i32* %scevgep3951, align 4
  %2087 = sext i32 %2085 to i64
  %2088 = shl nsw i64 %2087, 2
  %2089 = getelementptr inbounds i8, i8* %getch.i358, i64 %2088
  %2090 = bitcast i8* %2089 to float*
  %2091 = load float, float* %2090, align 4
  %2092 = sext i32 %2086 to i64
  %2093 = shl nsw i64 %2092, 2
  %2094 = getelementptr inbounds i8, i8* %getch.i358, i64 %2093
  %2095 = bitcast i8* %2094 to float*
  %2096 = load float, float* %2095, align 4
  %2097 = fadd reassoc ninf nsz float %2096, %2091
  %2098 = mul nsw i64 %2087, 12
  %2099 = getelementptr inbounds i8, i8* %48, i64 %2098
  %getch.i356 = getelementptr i8, i8* %2099, i64 8
  %2100 = bitcast i8* %getch.i356 to float*
  %2101 = load float, float* %2100, align 4
  %2102 = mul nsw i64 %2092, 12
  %2103 = getelementptr inbounds i8, i8* %48, i64 %2102
  %getch.i354 = getelementptr i8, i8* %2103, i64 8
  %2104 = bitcast i8* %getch.i354 to float*
  %2105 = load float, float* %2104, align 4
  %2106 = bitcast i8* %2099 to <2 x float>*
  %2107 = load <2 x float>, <2 x float>* %2106, align 4
  %2108 = bitcast i8* %2103 to <2 x float>*
  %2109 = load <2 x float>, <2 x float>* %2108, align 4
  %2110 = fsub reassoc ninf nsz <2 x float> %2107, %2109
  %2111 = fsub reassoc ninf nsz float %2101, %2105
  %2112 = fmul reassoc ninf nsz <2 x float> %2110, %2110
  %2113 = fmul reassoc ninf nsz float %2111, %2111
  %shift3820 = shufflevector <2 x float> %2112, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2114 = fadd reassoc ninf nsz <2 x float> %shift3820, %2112
  %2115 = extractelement <2 x float> %2114, i64 0
  %2116 = fadd reassoc ninf nsz float %2115, %2113
  %2117 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %2116)
  %2118 = fcmp reassoc ninf nsz ogt float %2097, 0.000000e+00
  %2119 = fcmp reassoc ninf nsz ogt float %2117, 0x3E112E0BE0000000
  %.0159 = select i1 %2118, i1 %2119, i1 false
  br i1 %.0159, label %true_block428, label %after_if430

after_for423.loopexit:                            ; preds = %after_if430
  br label %after_for423

after_for423:                                     ; preds = %after_for423.loopexit, %after_for409
  %2120 = getelementptr i8, i8* %48, i64 209024
  %2121 = bitcast i8* %2120 to i32*
  %2122 = load i32, i32* %2121, align 4
  %2123 = icmp slt i32 %2055, %2122
  br i1 %2123, label %for_loop_body435.lr.ph, label %after_for437

for_loop_body435.lr.ph:                           ; preds = %after_for423
  %getch.i349 = getelementptr i8, i8* %48, i64 40960
  %getch.i344 = getelementptr i8, i8* %48, i64 143360
  %2124 = sext i32 %2055 to i64
  %wide.trip.count3628 = sext i32 %2122 to i64
  br label %for_loop_body435

true_block428:                                    ; preds = %for_loop_body421
  %2125 = shl i64 %indvars.iv3630, 2
  %scevgep3955 = getelementptr i8, i8* %getch.i353, i64 %2125
  %scevgep39553956 = bitcast i8* %scevgep3955 to float*
  %2126 = load float, float* %scevgep39553956, align 4
  %neg431 = fsub reassoc ninf nsz float %2126, %2117
  %scevgep3959 = getelementptr float, float* %scevgep39553956, i64 8192
  %2127 = load float, float* %scevgep3959, align 4
  %2128 = fmul reassoc ninf nsz float %2127, %44
  %2129 = fadd reassoc ninf nsz float %2128, %2097
  %2130 = fdiv reassoc ninf nsz float %neg431, %2129
  %2131 = fdiv reassoc ninf nsz float %2130, %2117
  %2132 = fmul reassoc ninf nsz float %2131, %2111
  %2133 = fmul reassoc ninf nsz float %2132, %2091
  %2134 = fadd reassoc ninf nsz float %2133, %2101
  store float %2134, float* %2100, align 4
  %2135 = load float, float* %2104, align 4
  %2136 = insertelement <2 x float> poison, float %2131, i64 0
  %2137 = shufflevector <2 x float> %2136, <2 x float> poison, <2 x i32> zeroinitializer
  %2138 = fmul reassoc ninf nsz <2 x float> %2137, %2110
  %2139 = insertelement <2 x float> poison, float %2091, i64 0
  %2140 = shufflevector <2 x float> %2139, <2 x float> poison, <2 x i32> zeroinitializer
  %2141 = fmul reassoc ninf nsz <2 x float> %2138, %2140
  %2142 = fadd reassoc ninf nsz <2 x float> %2141, %2107
  store <2 x float> %2142, <2 x float>* %2106, align 4
  %2143 = load float, float* %2095, align 4
  %2144 = load <2 x float>, <2 x float>* %2108, align 4
  %2145 = insertelement <2 x float> poison, float %2143, i64 0
  %2146 = shufflevector <2 x float> %2145, <2 x float> poison, <2 x i32> zeroinitializer
  %2147 = fmul reassoc ninf nsz <2 x float> %2138, %2146
  %2148 = fsub reassoc ninf nsz <2 x float> %2144, %2147
  %2149 = fmul reassoc ninf nsz float %2132, %2143
  %2150 = fsub reassoc ninf nsz float %2135, %2149
  store <2 x float> %2148, <2 x float>* %2108, align 4
  store float %2150, float* %2104, align 4
  br label %after_if430

after_if430:                                      ; preds = %for_loop_body421, %true_block428
  %indvars.iv.next3631 = add nsw i64 %indvars.iv3630, 1
  %exitcond3634.not = icmp eq i64 %wide.trip.count3633, %indvars.iv.next3631
  br i1 %exitcond3634.not, label %after_for423.loopexit, label %for_loop_body421

for_loop_body435:                                 ; preds = %for_loop_body435.lr.ph, %after_if444
  %indvars.iv3625 = phi i64 [ %2124, %for_loop_body435.lr.ph ], [ %indvars.iv.next3626, %after_if444 ]
  %2151 = shl i64 %indvars.iv3625, 3
  %scevgep3941 = getelementptr i8, i8* %getch.i344, i64 %2151
  %scevgep39413942 = bitcast i8* %scevgep3941 to i32*
  %scevgep3943 = getelementptr i32, i32* %scevgep39413942, i64 -16384
  %2152 = load i32, i32* %scevgep3943, align 4
  %scevgep3940 = getelementptr i32, i32* %scevgep39413942, i64 -16383
  %2153 = load i32, i32* %scevgep3940, align 4
  %2154 = sext i32 %2152 to i64
  %2155 = shl nsw i64 %2154, 2
  %2156 = getelementptr inbounds i8, i8* %getch.i349, i64 %2155
  %2157 = bitcast i8* %2156 to float*
  %2158 = load float, float* %2157, align 4
  %2159 = sext i32 %2153 to i64
  %2160 = shl nsw i64 %2159, 2
  %2161 = getelementptr inbounds i8, i8* %getch.i349, i64 %2160
  %2162 = bitcast i8* %2161 to float*
  %2163 = load float, float* %2162, align 4
  %2164 = fadd reassoc ninf nsz float %2163, %2158
  %2165 = mul nsw i64 %2154, 12
  %2166 = getelementptr inbounds i8, i8* %48, i64 %2165
  %getch.i347 = getelementptr i8, i8* %2166, i64 8
  %2167 = bitcast i8* %getch.i347 to float*
  %2168 = load float, float* %2167, align 4
  %2169 = mul nsw i64 %2159, 12
  %2170 = getelementptr inbounds i8, i8* %48, i64 %2169
  %getch.i345 = getelementptr i8, i8* %2170, i64 8
  %2171 = bitcast i8* %getch.i345 to float*
  %2172 = load float, float* %2171, align 4
  %2173 = bitcast i8* %2166 to <2 x float>*
  %2174 = load <2 x float>, <2 x float>* %2173, align 4
  %2175 = bitcast i8* %2170 to <2 x float>*
  %2176 = load <2 x float>, <2 x float>* %2175, align 4
  %2177 = fsub reassoc ninf nsz <2 x float> %2174, %2176
  %2178 = fsub reassoc ninf nsz float %2168, %2172
  %2179 = fmul reassoc ninf nsz <2 x float> %2177, %2177
  %2180 = fmul reassoc ninf nsz float %2178, %2178
  %shift3821 = shufflevector <2 x float> %2179, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2181 = fadd reassoc ninf nsz <2 x float> %shift3821, %2179
  %2182 = extractelement <2 x float> %2181, i64 0
  %2183 = fadd reassoc ninf nsz float %2182, %2180
  %2184 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %2183)
  %2185 = fcmp reassoc ninf nsz ogt float %2164, 0.000000e+00
  %2186 = fcmp reassoc ninf nsz ogt float %2184, 0x3E112E0BE0000000
  %.0157 = select i1 %2185, i1 %2186, i1 false
  br i1 %.0157, label %true_block442, label %after_if444

after_for437.loopexit:                            ; preds = %after_if444
  br label %after_for437

after_for437:                                     ; preds = %after_for437.loopexit, %after_for423
  %.not = icmp eq i32 %21, 0
  br i1 %.not, label %after_if451, label %for_loop_test455.preheader

for_loop_test455.preheader:                       ; preds = %after_for437
  br i1 %26, label %for_loop_body452.lr.ph, label %after_for494

for_loop_body452.lr.ph:                           ; preds = %for_loop_test455.preheader
  %wide.trip.count3623 = zext i32 %3 to i64
  %2187 = add nsw i64 %wide.trip.count3623, -1
  %xtraiter3827 = and i64 %wide.trip.count3623, 7
  %2188 = icmp ult i64 %2187, 7
  br i1 %2188, label %for_loop_test459.preheader.unr-lcssa, label %for_loop_body452.lr.ph.new

for_loop_body452.lr.ph.new:                       ; preds = %for_loop_body452.lr.ph
  %unroll_iter3829 = and i64 %wide.trip.count3623, 4294967288
  %scevgep3882 = getelementptr i8, i8* %48, i64 61532
  %scevgep3914 = getelementptr i8, i8* %48, i64 73756
  br label %for_loop_body452

true_block442:                                    ; preds = %for_loop_body435
  %2189 = shl i64 %indvars.iv3625, 2
  %scevgep3944 = getelementptr i8, i8* %getch.i344, i64 %2189
  %scevgep39443945 = bitcast i8* %scevgep3944 to float*
  %2190 = load float, float* %scevgep39443945, align 4
  %neg445 = fsub reassoc ninf nsz float %2190, %2184
  %scevgep3948 = getelementptr float, float* %scevgep39443945, i64 8192
  %2191 = load float, float* %scevgep3948, align 4
  %2192 = fmul reassoc ninf nsz float %2191, %44
  %2193 = fadd reassoc ninf nsz float %2192, %2164
  %2194 = fdiv reassoc ninf nsz float %neg445, %2193
  %2195 = fdiv reassoc ninf nsz float %2194, %2184
  %2196 = fmul reassoc ninf nsz float %2195, %2178
  %2197 = fmul reassoc ninf nsz float %2196, %2158
  %2198 = fadd reassoc ninf nsz float %2197, %2168
  store float %2198, float* %2167, align 4
  %2199 = load float, float* %2171, align 4
  %2200 = insertelement <2 x float> poison, float %2195, i64 0
  %2201 = shufflevector <2 x float> %2200, <2 x float> poison, <2 x i32> zeroinitializer
  %2202 = fmul reassoc ninf nsz <2 x float> %2201, %2177
  %2203 = insertelement <2 x float> poison, float %2158, i64 0
  %2204 = shufflevector <2 x float> %2203, <2 x float> poison, <2 x i32> zeroinitializer
  %2205 = fmul reassoc ninf nsz <2 x float> %2202, %2204
  %2206 = fadd reassoc ninf nsz <2 x float> %2205, %2174
  store <2 x float> %2206, <2 x float>* %2173, align 4
  %2207 = load float, float* %2162, align 4
  %2208 = load <2 x float>, <2 x float>* %2175, align 4
  %2209 = insertelement <2 x float> poison, float %2207, i64 0
  %2210 = shufflevector <2 x float> %2209, <2 x float> poison, <2 x i32> zeroinitializer
  %2211 = fmul reassoc ninf nsz <2 x float> %2202, %2210
  %2212 = fsub reassoc ninf nsz <2 x float> %2208, %2211
  %2213 = fmul reassoc ninf nsz float %2196, %2207
  %2214 = fsub reassoc ninf nsz float %2199, %2213
  store <2 x float> %2212, <2 x float>* %2175, align 4
  store float %2214, float* %2171, align 4
  br label %after_if444

after_if444:                                      ; preds = %for_loop_body435, %true_block442
  %indvars.iv.next3626 = add nsw i64 %indvars.iv3625, 1
  %exitcond3629.not = icmp eq i64 %wide.trip.count3628, %indvars.iv.next3626
  br i1 %exitcond3629.not, label %after_for437.loopexit, label %for_loop_body435

after_if451.loopexit.unr-lcssa.loopexit:          ; preds = %for_loop_body488
  br label %after_if451.loopexit.unr-lcssa

after_if451.loopexit.unr-lcssa:                   ; preds = %after_if451.loopexit.unr-lcssa.loopexit, %for_loop_body488.lr.ph
  %indvars.iv3605.unr = phi i64 [ 0, %for_loop_body488.lr.ph ], [ %indvars.iv.next3606.1, %after_if451.loopexit.unr-lcssa.loopexit ]
  %lcmp.mod.not = icmp eq i64 %xtraiter, 0
  br i1 %lcmp.mod.not, label %after_if451, label %for_loop_body488.epil

for_loop_body488.epil:                            ; preds = %after_if451.loopexit.unr-lcssa
  %2215 = mul nuw nsw i64 %indvars.iv3605.unr, 12
  %2216 = getelementptr inbounds i8, i8* %getch.i323, i64 %2215
  %getch.i311.epil = getelementptr i8, i8* %2216, i64 8
  %2217 = bitcast i8* %getch.i311.epil to float*
  %2218 = load float, float* %2217, align 4
  %2219 = shl nuw nsw i64 %indvars.iv3605.unr, 2
  %2220 = getelementptr inbounds i8, i8* %getch.i320, i64 %2219
  %2221 = bitcast i8* %2220 to float*
  %2222 = load float, float* %2221, align 4
  %2223 = tail call reassoc ninf nsz float @llvm.maxnum.f32(float %2222, float 1.000000e+00)
  %2224 = fdiv reassoc ninf nsz float %2218, %2223
  %2225 = getelementptr inbounds i8, i8* %48, i64 %2215
  %getch.i308.epil = getelementptr i8, i8* %2225, i64 8
  %2226 = bitcast i8* %getch.i308.epil to float*
  %2227 = load float, float* %2226, align 4
  %2228 = fadd reassoc ninf nsz float %2227, %2224
  %2229 = bitcast i8* %2216 to <2 x float>*
  %2230 = load <2 x float>, <2 x float>* %2229, align 4
  %2231 = insertelement <2 x float> poison, float %2223, i64 0
  %2232 = shufflevector <2 x float> %2231, <2 x float> poison, <2 x i32> zeroinitializer
  %2233 = fdiv reassoc ninf nsz <2 x float> %2230, %2232
  %2234 = bitcast i8* %2225 to <2 x float>*
  %2235 = load <2 x float>, <2 x float>* %2234, align 4
  %2236 = fadd reassoc ninf nsz <2 x float> %2233, %2235
  store <2 x float> %2236, <2 x float>* %2234, align 4
  store float %2228, float* %2226, align 4
  br label %after_if451

after_if451:                                      ; preds = %for_loop_body488.epil, %after_if451.loopexit.unr-lcssa, %after_for437
  %2237 = fmul reassoc ninf nsz float %19, 5.000000e-01
  br i1 %26, label %for_loop_body492.lr.ph, label %after_for494

for_loop_body492.lr.ph:                           ; preds = %after_if451
  %getch.i307 = getelementptr i8, i8* %48, i64 45056
  %wide.trip.count = zext i32 %3 to i64
  %2238 = insertelement <2 x float> poison, float %5, i64 0
  %2239 = shufflevector <2 x float> %2238, <2 x float> poison, <2 x i32> zeroinitializer
  br label %for_loop_body492

for_loop_body452:                                 ; preds = %for_loop_body452, %for_loop_body452.lr.ph.new
  %lsr.iv3883 = phi i8* [ %scevgep3884, %for_loop_body452 ], [ %scevgep3882, %for_loop_body452.lr.ph.new ]
  %indvars.iv3620 = phi i64 [ 0, %for_loop_body452.lr.ph.new ], [ %indvars.iv.next3621.7, %for_loop_body452 ]
  %lsr.iv38833885 = bitcast i8* %lsr.iv3883 to float*
  %lsr.iv38833887 = bitcast i8* %lsr.iv3883 to <2 x float>*
  %scevgep3909 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -11
  %scevgep39093910 = bitcast <2 x float>* %scevgep3909 to i8*
  %uglygep3911 = getelementptr i8, i8* %scevgep39093910, i64 -4
  %uglygep39113912 = bitcast i8* %uglygep3911 to <2 x float>*
  store <2 x float> zeroinitializer, <2 x float>* %uglygep39113912, align 4
  %scevgep3913 = getelementptr float, float* %lsr.iv38833885, i64 -21
  store float 0.000000e+00, float* %scevgep3913, align 4
  %2240 = shl i64 %indvars.iv3620, 2
  %scevgep3935 = getelementptr i8, i8* %scevgep3914, i64 %2240
  %scevgep39353936 = bitcast i8* %scevgep3935 to float*
  %scevgep3937 = getelementptr float, float* %scevgep39353936, i64 -7
  store float 0.000000e+00, float* %scevgep3937, align 4
  %scevgep3907 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -10
  store <2 x float> zeroinitializer, <2 x float>* %scevgep3907, align 4
  %scevgep3906 = getelementptr float, float* %lsr.iv38833885, i64 -18
  store float 0.000000e+00, float* %scevgep3906, align 4
  %scevgep3932 = getelementptr float, float* %scevgep39353936, i64 -6
  store float 0.000000e+00, float* %scevgep3932, align 4
  %scevgep3902 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -8
  %scevgep39023903 = bitcast <2 x float>* %scevgep3902 to i8*
  %uglygep3904 = getelementptr i8, i8* %scevgep39023903, i64 -4
  %uglygep39043905 = bitcast i8* %uglygep3904 to <2 x float>*
  store <2 x float> zeroinitializer, <2 x float>* %uglygep39043905, align 4
  %scevgep3901 = getelementptr float, float* %lsr.iv38833885, i64 -15
  store float 0.000000e+00, float* %scevgep3901, align 4
  %scevgep3929 = getelementptr float, float* %scevgep39353936, i64 -5
  store float 0.000000e+00, float* %scevgep3929, align 4
  %scevgep3900 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -7
  store <2 x float> zeroinitializer, <2 x float>* %scevgep3900, align 4
  %scevgep3899 = getelementptr float, float* %lsr.iv38833885, i64 -12
  store float 0.000000e+00, float* %scevgep3899, align 4
  %scevgep3926 = getelementptr float, float* %scevgep39353936, i64 -4
  store float 0.000000e+00, float* %scevgep3926, align 4
  %scevgep3895 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -5
  %scevgep38953896 = bitcast <2 x float>* %scevgep3895 to i8*
  %uglygep3897 = getelementptr i8, i8* %scevgep38953896, i64 -4
  %uglygep38973898 = bitcast i8* %uglygep3897 to <2 x float>*
  store <2 x float> zeroinitializer, <2 x float>* %uglygep38973898, align 4
  %scevgep3894 = getelementptr float, float* %lsr.iv38833885, i64 -9
  store float 0.000000e+00, float* %scevgep3894, align 4
  %scevgep3923 = getelementptr float, float* %scevgep39353936, i64 -3
  store float 0.000000e+00, float* %scevgep3923, align 4
  %scevgep3893 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -4
  store <2 x float> zeroinitializer, <2 x float>* %scevgep3893, align 4
  %scevgep3892 = getelementptr float, float* %lsr.iv38833885, i64 -6
  store float 0.000000e+00, float* %scevgep3892, align 4
  %scevgep3920 = getelementptr float, float* %scevgep39353936, i64 -2
  store float 0.000000e+00, float* %scevgep3920, align 4
  %scevgep3888 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -2
  %scevgep38883889 = bitcast <2 x float>* %scevgep3888 to i8*
  %uglygep3890 = getelementptr i8, i8* %scevgep38883889, i64 -4
  %uglygep38903891 = bitcast i8* %uglygep3890 to <2 x float>*
  store <2 x float> zeroinitializer, <2 x float>* %uglygep38903891, align 4
  %scevgep3886 = getelementptr float, float* %lsr.iv38833885, i64 -3
  store float 0.000000e+00, float* %scevgep3886, align 4
  %scevgep3917 = getelementptr float, float* %scevgep39353936, i64 -1
  store float 0.000000e+00, float* %scevgep3917, align 4
  %scevgep3908 = getelementptr <2 x float>, <2 x float>* %lsr.iv38833887, i64 -1
  store <2 x float> zeroinitializer, <2 x float>* %scevgep3908, align 4
  store float 0.000000e+00, float* %lsr.iv38833885, align 4
  store float 0.000000e+00, float* %scevgep39353936, align 4
  %indvars.iv.next3621.7 = add nuw i64 %indvars.iv3620, 8
  %scevgep3884 = getelementptr i8, i8* %lsr.iv3883, i64 96
  %niter3830.ncmp.7 = icmp eq i64 %unroll_iter3829, %indvars.iv.next3621.7
  br i1 %niter3830.ncmp.7, label %for_loop_test459.preheader.unr-lcssa.loopexit, label %for_loop_body452

for_loop_test459.preheader.unr-lcssa.loopexit:    ; preds = %for_loop_body452
  br label %for_loop_test459.preheader.unr-lcssa

for_loop_test459.preheader.unr-lcssa:             ; preds = %for_loop_test459.preheader.unr-lcssa.loopexit, %for_loop_body452.lr.ph
  %indvars.iv3620.unr = phi i64 [ 0, %for_loop_body452.lr.ph ], [ %indvars.iv.next3621.7, %for_loop_test459.preheader.unr-lcssa.loopexit ]
  %lcmp.mod3828.not = icmp eq i64 %xtraiter3827, 0
  br i1 %lcmp.mod3828.not, label %for_loop_test459.preheader, label %for_loop_body452.epil.preheader

for_loop_body452.epil.preheader:                  ; preds = %for_loop_test459.preheader.unr-lcssa
  %2241 = shl i64 %indvars.iv3620.unr, 2
  %2242 = getelementptr i8, i8* %48, i64 %2241
  %scevgep38734324 = getelementptr i8, i8* %2242, i64 73728
  %2243 = mul i64 %indvars.iv3620.unr, 12
  %2244 = getelementptr i8, i8* %48, i64 %2243
  %scevgep38764325 = getelementptr i8, i8* %2244, i64 61448
  br label %for_loop_body452.epil

for_loop_body452.epil:                            ; preds = %for_loop_body452.epil.preheader, %for_loop_body452.epil
  %lsr.iv3877 = phi i8* [ %scevgep38764325, %for_loop_body452.epil.preheader ], [ %scevgep3878, %for_loop_body452.epil ]
  %epil.iter = phi i64 [ %epil.iter.next, %for_loop_body452.epil ], [ 0, %for_loop_body452.epil.preheader ]
  %lsr.iv38773879 = bitcast i8* %lsr.iv3877 to float*
  %lsr.iv38773880 = bitcast i8* %lsr.iv3877 to <2 x float>*
  %scevgep3881 = getelementptr <2 x float>, <2 x float>* %lsr.iv38773880, i64 -1
  store <2 x float> zeroinitializer, <2 x float>* %scevgep3881, align 4
  store float 0.000000e+00, float* %lsr.iv38773879, align 4
  %2245 = shl nuw nsw i64 %epil.iter, 2
  %scevgep3874 = getelementptr i8, i8* %scevgep38734324, i64 %2245
  %scevgep38743875 = bitcast i8* %scevgep3874 to float*
  store float 0.000000e+00, float* %scevgep38743875, align 4
  %epil.iter.next = add nuw nsw i64 %epil.iter, 1
  %scevgep3878 = getelementptr i8, i8* %lsr.iv3877, i64 12
  %epil.iter.cmp.not = icmp eq i64 %xtraiter3827, %epil.iter.next
  br i1 %epil.iter.cmp.not, label %for_loop_test459.preheader.loopexit, label %for_loop_body452.epil, !llvm.loop !6

for_loop_test459.preheader.loopexit:              ; preds = %for_loop_body452.epil
  br label %for_loop_test459.preheader

for_loop_test459.preheader:                       ; preds = %for_loop_test459.preheader.loopexit, %for_loop_test459.preheader.unr-lcssa
  br i1 true, label %for_loop_body456.lr.ph, label %after_for494

for_loop_body456.lr.ph:                           ; preds = %for_loop_test459.preheader
  %getch.i338 = getelementptr i8, i8* %48, i64 4452488
  %getch.i337 = getelementptr i8, i8* %48, i64 4305032
  %getch.i336 = getelementptr i8, i8* %48, i64 209028
  %getch.i327 = getelementptr i8, i8* %48, i64 4403336
  %getch.i324 = getelementptr i8, i8* %48, i64 40960
  %getch.i323 = getelementptr i8, i8* %48, i64 61440
  %getch.i320 = getelementptr i8, i8* %48, i64 73728
  br label %for_loop_body456

for_loop_body456:                                 ; preds = %for_loop_body456.lr.ph, %after_for462
  %lsr.iv3868 = phi i64 [ 0, %for_loop_body456.lr.ph ], [ %lsr.iv.next, %after_for462 ]
  %indvars.iv3615 = phi i64 [ 0, %for_loop_body456.lr.ph ], [ %indvars.iv.next3616, %after_for462 ]
  %2246 = shl nsw i64 %indvars.iv3615, 2
  %2247 = getelementptr inbounds i8, i8* %getch.i338, i64 %2246
  %2248 = bitcast i8* %2247 to i32*
  %2249 = load i32, i32* %2248, align 4
  %2250 = icmp sgt i32 %2249, 0
  br i1 %2250, label %for_loop_body460.lr.ph, label %after_for462

for_loop_body460.lr.ph:                           ; preds = %for_loop_body456
  %2251 = mul nuw nsw i64 %indvars.iv3615, 12
  %2252 = getelementptr inbounds i8, i8* %48, i64 %2251
  %getch.i325 = getelementptr i8, i8* %2252, i64 8
  %2253 = bitcast i8* %getch.i325 to float*
  %2254 = getelementptr inbounds i8, i8* %getch.i324, i64 %2246
  %2255 = bitcast i8* %2254 to float*
  %2256 = getelementptr inbounds i8, i8* %getch.i323, i64 %2251
  %getch.i321 = getelementptr i8, i8* %2256, i64 8
  %2257 = bitcast i8* %getch.i321 to float*
  %2258 = getelementptr inbounds i8, i8* %getch.i320, i64 %2246
  %2259 = bitcast i8* %2258 to float*
  %wide.trip.count3613 = zext i32 %2249 to i64
  %2260 = bitcast i8* %2252 to <2 x float>*
  %2261 = bitcast i8* %2256 to <2 x float>*
  br label %for_loop_body460

for_loop_test491.preheader:                       ; preds = %after_for462
  br i1 true, label %for_loop_body488.lr.ph, label %after_for494

for_loop_body488.lr.ph:                           ; preds = %for_loop_test491.preheader
  %xtraiter = and i64 %wide.trip.count3623, 1
  %2262 = icmp eq i32 %3, 1
  br i1 %2262, label %after_if451.loopexit.unr-lcssa, label %for_loop_body488.lr.ph.new

for_loop_body488.lr.ph.new:                       ; preds = %for_loop_body488.lr.ph
  %unroll_iter = and i64 %wide.trip.count3623, 4294967294
  %scevgep3862 = getelementptr i8, i8* %48, i64 73732
  br label %for_loop_body488

for_loop_body460:                                 ; preds = %for_loop_body460.lr.ph, %after_if466
  %lsr.iv3871 = phi i64 [ %wide.trip.count3613, %for_loop_body460.lr.ph ], [ %lsr.iv.next3872, %after_if466 ]
  %lsr.iv3869 = phi i64 [ %lsr.iv3868, %for_loop_body460.lr.ph ], [ %lsr.iv.next3870, %after_if466 ]
  %2263 = ashr exact i64 %lsr.iv3869, 30
  %2264 = getelementptr inbounds i8, i8* %getch.i337, i64 %2263
  %2265 = bitcast i8* %2264 to i32*
  %2266 = load i32, i32* %2265, align 4
  %2267 = sext i32 %2266 to i64
  %2268 = mul nsw i64 %2267, 12
  %2269 = getelementptr inbounds i8, i8* %getch.i336, i64 %2268
  %2270 = bitcast i8* %2269 to i32*
  %2271 = load i32, i32* %2270, align 4
  %getch.i335 = getelementptr i8, i8* %2269, i64 4
  %2272 = bitcast i8* %getch.i335 to i32*
  %2273 = load i32, i32* %2272, align 4
  %getch.i334 = getelementptr i8, i8* %2269, i64 8
  %2274 = bitcast i8* %getch.i334 to i32*
  %2275 = load i32, i32* %2274, align 4
  %2276 = sext i32 %2271 to i64
  %2277 = mul nsw i64 %2276, 12
  %2278 = getelementptr inbounds i8, i8* %48, i64 %2277
  %getch.i332 = getelementptr i8, i8* %2278, i64 8
  %2279 = bitcast i8* %getch.i332 to float*
  %2280 = load float, float* %2279, align 4
  %2281 = sext i32 %2273 to i64
  %2282 = mul nsw i64 %2281, 12
  %2283 = getelementptr inbounds i8, i8* %48, i64 %2282
  %2284 = bitcast i8* %2283 to float*
  %getch.i331 = getelementptr i8, i8* %2283, i64 4
  %2285 = bitcast i8* %getch.i331 to float*
  %2286 = load float, float* %2285, align 4
  %getch.i330 = getelementptr i8, i8* %2283, i64 8
  %2287 = bitcast i8* %getch.i330 to float*
  %2288 = sext i32 %2275 to i64
  %2289 = mul nsw i64 %2288, 12
  %2290 = getelementptr inbounds i8, i8* %48, i64 %2289
  %getch.i328 = getelementptr i8, i8* %2290, i64 8
  %2291 = bitcast i8* %getch.i328 to float*
  %2292 = load float, float* %2291, align 4
  %2293 = fsub reassoc ninf nsz float %2292, %2280
  %2294 = bitcast i8* %2278 to <2 x float>*
  %2295 = load <2 x float>, <2 x float>* %2294, align 4
  %2296 = load float, float* %2284, align 4
  %2297 = load float, float* %2287, align 4
  %2298 = bitcast i8* %2290 to <2 x float>*
  %2299 = load <2 x float>, <2 x float>* %2298, align 4
  %2300 = extractelement <2 x float> %2295, i64 1
  %2301 = fsub reassoc ninf nsz float %2286, %2300
  %2302 = insertelement <2 x float> poison, float %2296, i64 0
  %2303 = insertelement <2 x float> %2302, float %2297, i64 1
  %2304 = insertelement <2 x float> %2295, float %2280, i64 1
  %2305 = fsub reassoc ninf nsz <2 x float> %2303, %2304
  %shuffle = shufflevector <2 x float> %2305, <2 x float> poison, <2 x i32> <i32 1, i32 0>
  %2306 = fsub reassoc ninf nsz <2 x float> %2299, %2295
  %2307 = fmul reassoc ninf nsz float %2293, %2301
  %2308 = extractelement <2 x float> %2306, i64 1
  %2309 = extractelement <2 x float> %2305, i64 1
  %2310 = fmul reassoc ninf nsz float %2308, %2309
  %2311 = fsub reassoc ninf nsz float %2307, %2310
  %2312 = fmul reassoc ninf nsz <2 x float> %2306, %shuffle
  %2313 = insertelement <2 x float> poison, float %2293, i64 0
  %2314 = shufflevector <2 x float> %2313, <2 x float> %2306, <2 x i32> <i32 0, i32 2>
  %2315 = insertelement <2 x float> %2305, float %2301, i64 1
  %2316 = fmul reassoc ninf nsz <2 x float> %2314, %2315
  %2317 = fsub reassoc ninf nsz <2 x float> %2312, %2316
  %2318 = fmul reassoc ninf nsz float %2311, %2311
  %2319 = fmul reassoc ninf nsz <2 x float> %2317, %2317
  %shift3822 = shufflevector <2 x float> %2319, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2320 = fadd reassoc ninf nsz <2 x float> %2319, %shift3822
  %2321 = extractelement <2 x float> %2320, i64 0
  %2322 = fadd reassoc ninf nsz float %2321, %2318
  %2323 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %2322)
  %2324 = fcmp reassoc ninf nsz ogt float %2323, 0x3E112E0BE0000000
  br i1 %2324, label %true_block464, label %after_if466

after_for462.loopexit:                            ; preds = %after_if466
  br label %after_for462

after_for462:                                     ; preds = %after_for462.loopexit, %for_loop_body456
  %indvars.iv.next3616 = add nuw nsw i64 %indvars.iv3615, 1
  %lsr.iv.next = add i64 %lsr.iv3868, 51539607552
  %exitcond3619.not = icmp eq i64 %indvars.iv.next3616, %wide.trip.count3623
  br i1 %exitcond3619.not, label %for_loop_test491.preheader, label %for_loop_body456

true_block464:                                    ; preds = %for_loop_body460
  %2325 = fdiv reassoc ninf nsz float %2311, %2323
  %2326 = insertelement <2 x float> poison, float %2323, i64 0
  %2327 = shufflevector <2 x float> %2326, <2 x float> poison, <2 x i32> zeroinitializer
  %2328 = fdiv reassoc ninf nsz <2 x float> %2317, %2327
  %2329 = getelementptr inbounds i8, i8* %getch.i327, i64 %2263
  %2330 = bitcast i8* %2329 to float*
  %2331 = load float, float* %2330, align 4
  %2332 = load <2 x float>, <2 x float>* %2260, align 4
  %2333 = load float, float* %2253, align 4
  %2334 = fsub reassoc ninf nsz float %2333, %2280
  %2335 = extractelement <2 x float> %2328, i64 1
  %2336 = fmul reassoc ninf nsz float %2334, %2335
  %2337 = extractelement <2 x float> %2305, i64 0
  %2338 = extractelement <2 x float> %2306, i64 0
  %2339 = fmul reassoc ninf nsz float %2338, %2337
  %2340 = fmul reassoc ninf nsz float %2308, %2301
  %2341 = fmul reassoc ninf nsz float %2293, %2309
  %2342 = fadd reassoc ninf nsz float %2340, %2339
  %2343 = fadd reassoc ninf nsz float %2342, %2341
  %2344 = fsub reassoc ninf nsz <2 x float> %2332, %2295
  %2345 = extractelement <2 x float> %2344, i64 0
  %2346 = fmul reassoc ninf nsz float %2345, %2325
  %shift3823 = shufflevector <2 x float> %2344, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2347 = fmul reassoc ninf nsz <2 x float> %shift3823, %2328
  %2348 = extractelement <2 x float> %2347, i64 0
  %2349 = fadd reassoc ninf nsz float %2348, %2346
  %2350 = fadd reassoc ninf nsz float %2349, %2336
  %2351 = fmul reassoc ninf nsz float %2350, %2331
  %2352 = shufflevector <2 x float> %2306, <2 x float> %2305, <2 x i32> <i32 0, i32 2>
  %2353 = fmul reassoc ninf nsz <2 x float> %2352, %2352
  %2354 = insertelement <2 x float> poison, float %2308, i64 0
  %2355 = insertelement <2 x float> %2354, float %2301, i64 1
  %2356 = fmul reassoc ninf nsz <2 x float> %2355, %2355
  %2357 = insertelement <2 x float> %2305, float %2293, i64 0
  %2358 = fmul reassoc ninf nsz <2 x float> %2357, %2357
  %2359 = fadd reassoc ninf nsz <2 x float> %2356, %2353
  %2360 = fadd reassoc ninf nsz <2 x float> %2359, %2358
  %shift3824 = shufflevector <2 x float> %2360, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2361 = fmul reassoc ninf nsz <2 x float> %2360, %shift3824
  %2362 = extractelement <2 x float> %2361, i64 0
  %2363 = fmul reassoc ninf nsz float %2343, %2343
  %2364 = fsub reassoc ninf nsz float %2362, %2363
  %2365 = fcmp reassoc ninf nsz ogt float %2364, 0x3C32725DE0000000
  br i1 %2365, label %true_block467, label %after_if469

after_if466:                                      ; preds = %after_if469, %true_block476, %true_block473, %true_block470, %for_loop_body460
  %lsr.iv.next3870 = add i64 %lsr.iv3869, 4294967296
  %lsr.iv.next3872 = add nsw i64 %lsr.iv3871, -1
  %exitcond3614.not = icmp eq i64 %lsr.iv.next3872, 0
  br i1 %exitcond3614.not, label %after_for462.loopexit, label %for_loop_body460

true_block467:                                    ; preds = %true_block464
  %2366 = shufflevector <2 x float> %2305, <2 x float> %2306, <2 x i32> <i32 0, i32 3>
  %2367 = fmul reassoc ninf nsz <2 x float> %2344, %2366
  %2368 = shufflevector <2 x float> %2344, <2 x float> poison, <2 x i32> <i32 1, i32 0>
  %2369 = insertelement <2 x float> poison, float %2301, i64 0
  %2370 = shufflevector <2 x float> %2369, <2 x float> %2306, <2 x i32> <i32 0, i32 2>
  %2371 = fmul reassoc ninf nsz <2 x float> %2368, %2370
  %2372 = fadd reassoc ninf nsz <2 x float> %2367, %2371
  %2373 = insertelement <2 x float> poison, float %2334, i64 0
  %2374 = shufflevector <2 x float> %2373, <2 x float> poison, <2 x i32> zeroinitializer
  %2375 = insertelement <2 x float> poison, float %2309, i64 0
  %2376 = insertelement <2 x float> %2375, float %2293, i64 1
  %2377 = fmul reassoc ninf nsz <2 x float> %2374, %2376
  %2378 = fadd reassoc ninf nsz <2 x float> %2372, %2377
  %2379 = fmul reassoc ninf nsz <2 x float> %2378, %2360
  %2380 = shufflevector <2 x float> %2378, <2 x float> poison, <2 x i32> <i32 1, i32 0>
  %2381 = insertelement <2 x float> poison, float %2343, i64 0
  %2382 = shufflevector <2 x float> %2381, <2 x float> poison, <2 x i32> zeroinitializer
  %2383 = fmul reassoc ninf nsz <2 x float> %2380, %2382
  %2384 = fsub reassoc ninf nsz <2 x float> %2379, %2383
  %2385 = insertelement <2 x float> poison, float %2364, i64 0
  %2386 = shufflevector <2 x float> %2385, <2 x float> poison, <2 x i32> zeroinitializer
  %2387 = fdiv reassoc ninf nsz <2 x float> %2384, %2386
  %shift3825 = shufflevector <2 x float> %2387, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2388 = fadd reassoc ninf nsz <2 x float> %shift3825, %2387
  %2389 = extractelement <2 x float> %2388, i64 0
  %2390 = fsub reassoc ninf nsz float 1.000000e+00, %2389
  br label %after_if469

after_if469:                                      ; preds = %true_block464, %true_block467
  %.0153 = phi float [ %2390, %true_block467 ], [ -1.000000e+00, %true_block464 ]
  %2391 = phi <2 x float> [ %2387, %true_block467 ], [ <float -1.000000e+00, float -1.000000e+00>, %true_block464 ]
  %2392 = fcmp reassoc ninf nsz olt float %2351, %19
  br i1 %2392, label %true_block470, label %after_if466

true_block470:                                    ; preds = %after_if469
  %2393 = extractelement <2 x float> %2391, i64 0
  %2394 = tail call reassoc ninf nsz float @llvm.minnum.f32(float %.0153, float %2393)
  %2395 = extractelement <2 x float> %2391, i64 1
  %2396 = tail call reassoc ninf nsz float @llvm.minnum.f32(float %2394, float %2395)
  %2397 = fcmp reassoc ninf nsz ult float %2396, 0xBFA99999A0000000
  br i1 %2397, label %after_if466, label %true_block473

true_block473:                                    ; preds = %true_block470
  %2398 = tail call reassoc ninf nsz float @llvm.maxnum.f32(float %.0153, float 0.000000e+00)
  %2399 = call reassoc ninf nsz <2 x float> @llvm.maxnum.v2f32(<2 x float> %2391, <2 x float> zeroinitializer)
  %2400 = extractelement <2 x float> %2399, i64 0
  %2401 = fadd reassoc ninf nsz float %2400, %2398
  %2402 = extractelement <2 x float> %2399, i64 1
  %2403 = fadd reassoc ninf nsz float %2401, %2402
  %2404 = fdiv reassoc ninf nsz float %2398, %2403
  %2405 = fmul reassoc ninf nsz float %2404, %2404
  %2406 = shl nsw i64 %2276, 2
  %2407 = getelementptr inbounds i8, i8* %getch.i324, i64 %2406
  %2408 = bitcast i8* %2407 to float*
  %2409 = load float, float* %2408, align 4
  %2410 = fmul reassoc ninf nsz float %2405, %2409
  %2411 = shl nsw i64 %2281, 2
  %2412 = getelementptr inbounds i8, i8* %getch.i324, i64 %2411
  %2413 = bitcast i8* %2412 to float*
  %2414 = shl nsw i64 %2288, 2
  %2415 = getelementptr inbounds i8, i8* %getch.i324, i64 %2414
  %2416 = bitcast i8* %2415 to float*
  %2417 = insertelement <2 x float> poison, float %2403, i64 0
  %2418 = shufflevector <2 x float> %2417, <2 x float> poison, <2 x i32> zeroinitializer
  %2419 = fdiv reassoc ninf nsz <2 x float> %2399, %2418
  %2420 = load float, float* %2413, align 4
  %2421 = fmul reassoc ninf nsz <2 x float> %2419, %2419
  %2422 = load float, float* %2416, align 4
  %2423 = insertelement <2 x float> poison, float %2420, i64 0
  %2424 = insertelement <2 x float> %2423, float %2422, i64 1
  %2425 = fmul reassoc ninf nsz <2 x float> %2421, %2424
  %2426 = extractelement <2 x float> %2425, i64 0
  %2427 = fadd reassoc ninf nsz float %2426, %2410
  %2428 = extractelement <2 x float> %2425, i64 1
  %2429 = fadd reassoc ninf nsz float %2427, %2428
  %2430 = load float, float* %2255, align 4
  %2431 = fadd reassoc ninf nsz float %2429, %2430
  %2432 = fcmp reassoc ninf nsz ogt float %2431, 0.000000e+00
  br i1 %2432, label %true_block476, label %after_if466

true_block476:                                    ; preds = %true_block473
  %2433 = fsub reassoc ninf nsz float %19, %2351
  %2434 = fmul reassoc ninf nsz float %2433, %2331
  %2435 = fdiv reassoc ninf nsz float %2434, %2431
  %2436 = fmul reassoc ninf nsz float %2435, %2325
  %2437 = load float, float* %2257, align 4
  %2438 = getelementptr inbounds i8, i8* %getch.i323, i64 %2277
  %getch.i318 = getelementptr i8, i8* %2438, i64 8
  %2439 = bitcast i8* %getch.i318 to float*
  %2440 = getelementptr inbounds i8, i8* %getch.i320, i64 %2406
  %2441 = bitcast i8* %2440 to float*
  %2442 = getelementptr inbounds i8, i8* %getch.i323, i64 %2282
  %getch.i316 = getelementptr i8, i8* %2442, i64 8
  %2443 = bitcast i8* %getch.i316 to float*
  %2444 = getelementptr inbounds i8, i8* %getch.i320, i64 %2411
  %2445 = bitcast i8* %2444 to float*
  %2446 = getelementptr inbounds i8, i8* %getch.i323, i64 %2289
  %2447 = bitcast i8* %2446 to float*
  %getch.i315 = getelementptr i8, i8* %2446, i64 4
  %2448 = insertelement <2 x float> poison, float %2435, i64 0
  %2449 = shufflevector <2 x float> %2448, <2 x float> poison, <2 x i32> zeroinitializer
  %2450 = fmul reassoc ninf nsz <2 x float> %2449, %2328
  %2451 = extractelement <2 x float> %2450, i64 1
  %2452 = fmul reassoc ninf nsz float %2430, %2451
  %2453 = fadd reassoc ninf nsz float %2437, %2452
  %2454 = load <2 x float>, <2 x float>* %2261, align 4
  %2455 = insertelement <2 x float> poison, float %2430, i64 0
  %2456 = shufflevector <2 x float> %2455, <2 x float> poison, <2 x i32> zeroinitializer
  %2457 = insertelement <2 x float> poison, float %2436, i64 0
  %2458 = shufflevector <2 x float> %2457, <2 x float> %2450, <2 x i32> <i32 0, i32 2>
  %2459 = fmul reassoc ninf nsz <2 x float> %2456, %2458
  %2460 = fadd reassoc ninf nsz <2 x float> %2454, %2459
  store <2 x float> %2460, <2 x float>* %2261, align 4
  store float %2453, float* %2257, align 4
  %2461 = load float, float* %2259, align 4
  %2462 = fadd reassoc ninf nsz float %2461, 1.000000e+00
  store float %2462, float* %2259, align 4
  %2463 = load float, float* %2408, align 4
  %2464 = fmul reassoc ninf nsz float %2463, %2404
  %2465 = load float, float* %2439, align 4
  %2466 = fmul reassoc ninf nsz float %2464, %2451
  %2467 = fsub reassoc ninf nsz float %2465, %2466
  %2468 = bitcast i8* %2438 to <2 x float>*
  %2469 = load <2 x float>, <2 x float>* %2468, align 4
  %2470 = insertelement <2 x float> poison, float %2464, i64 0
  %2471 = shufflevector <2 x float> %2470, <2 x float> poison, <2 x i32> zeroinitializer
  %2472 = fmul reassoc ninf nsz <2 x float> %2471, %2458
  %2473 = fsub reassoc ninf nsz <2 x float> %2469, %2472
  store <2 x float> %2473, <2 x float>* %2468, align 4
  store float %2467, float* %2439, align 4
  %2474 = load float, float* %2441, align 4
  %2475 = fadd reassoc ninf nsz float %2474, %2404
  store float %2475, float* %2441, align 4
  %2476 = load float, float* %2413, align 4
  %2477 = extractelement <2 x float> %2419, i64 0
  %2478 = fmul reassoc ninf nsz float %2476, %2477
  %2479 = load float, float* %2443, align 4
  %2480 = fmul reassoc ninf nsz float %2478, %2451
  %2481 = fsub reassoc ninf nsz float %2479, %2480
  %2482 = bitcast i8* %2442 to <2 x float>*
  %2483 = load <2 x float>, <2 x float>* %2482, align 4
  %2484 = insertelement <2 x float> poison, float %2478, i64 0
  %2485 = shufflevector <2 x float> %2484, <2 x float> poison, <2 x i32> zeroinitializer
  %2486 = fmul reassoc ninf nsz <2 x float> %2485, %2458
  %2487 = fsub reassoc ninf nsz <2 x float> %2483, %2486
  store <2 x float> %2487, <2 x float>* %2482, align 4
  store float %2481, float* %2443, align 4
  %2488 = load float, float* %2445, align 4
  %2489 = fadd reassoc ninf nsz float %2488, %2477
  store float %2489, float* %2445, align 4
  %2490 = load float, float* %2416, align 4
  %2491 = extractelement <2 x float> %2419, i64 1
  %2492 = fmul reassoc ninf nsz float %2490, %2491
  %2493 = load float, float* %2447, align 4
  %2494 = bitcast i8* %getch.i315 to <2 x float>*
  %2495 = load <2 x float>, <2 x float>* %2494, align 4
  %2496 = fmul reassoc ninf nsz float %2492, %2436
  %2497 = fsub reassoc ninf nsz float %2493, %2496
  %2498 = insertelement <2 x float> poison, float %2492, i64 0
  %2499 = shufflevector <2 x float> %2498, <2 x float> poison, <2 x i32> zeroinitializer
  %2500 = fmul reassoc ninf nsz <2 x float> %2499, %2450
  %2501 = fsub reassoc ninf nsz <2 x float> %2495, %2500
  store float %2497, float* %2447, align 4
  store <2 x float> %2501, <2 x float>* %2494, align 4
  %2502 = getelementptr inbounds i8, i8* %getch.i320, i64 %2414
  %2503 = bitcast i8* %2502 to float*
  %2504 = load float, float* %2503, align 4
  %2505 = fadd reassoc ninf nsz float %2504, %2491
  store float %2505, float* %2503, align 4
  br label %after_if466

for_loop_body488:                                 ; preds = %for_loop_body488, %for_loop_body488.lr.ph.new
  %lsr.iv3842 = phi i8* [ %scevgep3843, %for_loop_body488 ], [ %48, %for_loop_body488.lr.ph.new ]
  %indvars.iv3605 = phi i64 [ 0, %for_loop_body488.lr.ph.new ], [ %indvars.iv.next3606.1, %for_loop_body488 ]
  %lsr.iv38423844 = bitcast i8* %lsr.iv3842 to <2 x float>*
  %lsr.iv38423852 = bitcast i8* %lsr.iv3842 to float*
  %scevgep3861 = getelementptr float, float* %lsr.iv38423852, i64 15362
  %2506 = load float, float* %scevgep3861, align 4
  %2507 = shl i64 %indvars.iv3605, 2
  %scevgep3865 = getelementptr i8, i8* %scevgep3862, i64 %2507
  %scevgep38653866 = bitcast i8* %scevgep3865 to float*
  %scevgep3867 = getelementptr float, float* %scevgep38653866, i64 -1
  %2508 = load float, float* %scevgep3867, align 4
  %2509 = tail call reassoc ninf nsz float @llvm.maxnum.f32(float %2508, float 1.000000e+00)
  %2510 = fdiv reassoc ninf nsz float %2506, %2509
  %scevgep3859 = getelementptr float, float* %lsr.iv38423852, i64 2
  %2511 = load float, float* %scevgep3859, align 4
  %2512 = fadd reassoc ninf nsz float %2511, %2510
  %scevgep3860 = getelementptr <2 x float>, <2 x float>* %lsr.iv38423844, i64 7680
  %2513 = load <2 x float>, <2 x float>* %scevgep3860, align 4
  %2514 = insertelement <2 x float> poison, float %2509, i64 0
  %2515 = shufflevector <2 x float> %2514, <2 x float> poison, <2 x i32> zeroinitializer
  %2516 = fdiv reassoc ninf nsz <2 x float> %2513, %2515
  %2517 = load <2 x float>, <2 x float>* %lsr.iv38423844, align 4
  %2518 = fadd reassoc ninf nsz <2 x float> %2516, %2517
  store <2 x float> %2518, <2 x float>* %lsr.iv38423844, align 4
  store float %2512, float* %scevgep3859, align 4
  %scevgep3858 = getelementptr float, float* %lsr.iv38423852, i64 15365
  %2519 = load float, float* %scevgep3858, align 4
  %2520 = load float, float* %scevgep38653866, align 4
  %2521 = tail call reassoc ninf nsz float @llvm.maxnum.f32(float %2520, float 1.000000e+00)
  %2522 = fdiv reassoc ninf nsz float %2519, %2521
  %scevgep3853 = getelementptr float, float* %lsr.iv38423852, i64 5
  %2523 = load float, float* %scevgep3853, align 4
  %2524 = fadd reassoc ninf nsz float %2523, %2522
  %scevgep3854 = getelementptr <2 x float>, <2 x float>* %lsr.iv38423844, i64 7681
  %scevgep38543855 = bitcast <2 x float>* %scevgep3854 to i8*
  %uglygep3856 = getelementptr i8, i8* %scevgep38543855, i64 4
  %uglygep38563857 = bitcast i8* %uglygep3856 to <2 x float>*
  %2525 = load <2 x float>, <2 x float>* %uglygep38563857, align 4
  %2526 = insertelement <2 x float> poison, float %2521, i64 0
  %2527 = shufflevector <2 x float> %2526, <2 x float> poison, <2 x i32> zeroinitializer
  %2528 = fdiv reassoc ninf nsz <2 x float> %2525, %2527
  %scevgep3848 = getelementptr <2 x float>, <2 x float>* %lsr.iv38423844, i64 1
  %scevgep38483849 = bitcast <2 x float>* %scevgep3848 to i8*
  %uglygep3850 = getelementptr i8, i8* %scevgep38483849, i64 4
  %uglygep38503851 = bitcast i8* %uglygep3850 to <2 x float>*
  %2529 = load <2 x float>, <2 x float>* %uglygep38503851, align 4
  %2530 = fadd reassoc ninf nsz <2 x float> %2528, %2529
  store <2 x float> %2530, <2 x float>* %uglygep38503851, align 4
  store float %2524, float* %scevgep3853, align 4
  %indvars.iv.next3606.1 = add nuw i64 %indvars.iv3605, 2
  %scevgep3843 = getelementptr i8, i8* %lsr.iv3842, i64 24
  %niter.ncmp.1 = icmp eq i64 %unroll_iter, %indvars.iv.next3606.1
  br i1 %niter.ncmp.1, label %after_if451.loopexit.unr-lcssa.loopexit, label %for_loop_body488

for_loop_body492:                                 ; preds = %for_loop_body492.lr.ph, %after_if498
  %lsr.iv = phi i8* [ %48, %for_loop_body492.lr.ph ], [ %scevgep, %after_if498 ]
  %indvars.iv = phi i64 [ 0, %for_loop_body492.lr.ph ], [ %indvars.iv.next, %after_if498 ]
  %lsr.iv3831 = bitcast i8* %lsr.iv to <2 x float>*
  %lsr.iv3833 = bitcast i8* %lsr.iv to float*
  %2531 = shl nuw nsw i64 %indvars.iv, 2
  %scevgep3840 = getelementptr i8, i8* %getch.i307, i64 %2531
  %scevgep38403841 = bitcast i8* %scevgep3840 to i32*
  %2532 = load i32, i32* %scevgep38403841, align 4
  %2533 = icmp slt i32 %2532, 0
  br i1 %2533, label %true_block496, label %after_if498

after_for494.loopexit:                            ; preds = %after_if498
  br label %after_for494

after_for494:                                     ; preds = %after_for494.loopexit, %for_loop_test455.preheader, %for_loop_test459.preheader, %for_loop_test491.preheader, %after_if451
  ret void

true_block496:                                    ; preds = %for_loop_body492
  %scevgep3839 = getelementptr float, float* %lsr.iv3833, i64 2
  %2534 = load float, float* %scevgep3839, align 4
  %2535 = fsub reassoc ninf nsz float %2237, %2534
  %2536 = fcmp reassoc ninf nsz ogt float %2535, 0.000000e+00
  br i1 %2536, label %true_block499, label %after_if498

after_if498.sink.split:                           ; preds = %true_block499, %true_block505
  %2537 = phi <2 x float> [ %2562, %true_block505 ], [ %2547, %true_block499 ]
  store <2 x float> %2537, <2 x float>* %lsr.iv3831, align 4
  br label %after_if498

after_if498:                                      ; preds = %after_if498.sink.split, %for_loop_body492, %false_block503, %true_block496
  %scevgep3837 = getelementptr float, float* %lsr.iv3833, i64 2
  %2538 = load float, float* %scevgep3837, align 4
  %scevgep3836 = getelementptr float, float* %lsr.iv3833, i64 3074
  %2539 = load float, float* %scevgep3836, align 4
  %2540 = fsub reassoc ninf nsz float %2538, %2539
  %2541 = fdiv reassoc ninf nsz float %2540, %5
  %2542 = load <2 x float>, <2 x float>* %lsr.iv3831, align 4
  %scevgep3835 = getelementptr <2 x float>, <2 x float>* %lsr.iv3831, i64 1536
  %2543 = load <2 x float>, <2 x float>* %scevgep3835, align 4
  %2544 = fsub reassoc ninf nsz <2 x float> %2542, %2543
  %2545 = fdiv reassoc ninf nsz <2 x float> %2544, %2239
  %scevgep3832 = getelementptr <2 x float>, <2 x float>* %lsr.iv3831, i64 3072
  store <2 x float> %2545, <2 x float>* %scevgep3832, align 4
  %scevgep3834 = getelementptr float, float* %lsr.iv3833, i64 6146
  store float %2541, float* %scevgep3834, align 4
  %indvars.iv.next = add nuw nsw i64 %indvars.iv, 1
  %scevgep = getelementptr i8, i8* %lsr.iv, i64 12
  %exitcond.not = icmp eq i64 %wide.trip.count, %indvars.iv.next
  br i1 %exitcond.not, label %after_for494.loopexit, label %for_loop_body492

true_block499:                                    ; preds = %true_block496
  store float %2237, float* %scevgep3839, align 4
  %2546 = load <2 x float>, <2 x float>* %lsr.iv3831, align 4
  %scevgep3838 = getelementptr <2 x float>, <2 x float>* %lsr.iv3831, i64 1536
  %2547 = load <2 x float>, <2 x float>* %scevgep3838, align 4
  %2548 = fsub reassoc ninf nsz <2 x float> %2546, %2547
  %2549 = fmul reassoc ninf nsz <2 x float> %2548, %2548
  %shift3826 = shufflevector <2 x float> %2549, <2 x float> poison, <2 x i32> <i32 1, i32 undef>
  %2550 = fadd reassoc ninf nsz <2 x float> %shift3826, %2549
  %2551 = extractelement <2 x float> %2550, i64 0
  %2552 = tail call reassoc ninf nsz float @llvm.sqrt.f32(float %2551)
  %2553 = fmul reassoc ninf nsz float %2535, %23
  %2554 = fcmp reassoc ninf nsz olt float %2552, %2553
  br i1 %2554, label %after_if498.sink.split, label %false_block503

false_block503:                                   ; preds = %true_block499
  %2555 = fcmp reassoc ninf nsz ogt float %2552, 0x3E112E0BE0000000
  br i1 %2555, label %true_block505, label %after_if498

true_block505:                                    ; preds = %false_block503
  %2556 = fmul reassoc ninf nsz float %2535, %25
  %2557 = fdiv reassoc ninf nsz float %2556, %2552
  %2558 = tail call reassoc ninf nsz float @llvm.minnum.f32(float %2557, float 1.000000e+00)
  %2559 = insertelement <2 x float> poison, float %2558, i64 0
  %2560 = shufflevector <2 x float> %2559, <2 x float> poison, <2 x i32> zeroinitializer
  %2561 = fmul reassoc ninf nsz <2 x float> %2560, %2548
  %2562 = fsub reassoc ninf nsz <2 x float> %2546, %2561
  br label %after_if498.sink.split
}

; Function Attrs: mustprogress nocallback nofree nosync nounwind readnone speculatable willreturn
declare float @llvm.sqrt.f32(float) #1

; Function Attrs: mustprogress nocallback nofree nosync nounwind readnone speculatable willreturn
declare float @llvm.minnum.f32(float, float) #1

; Function Attrs: mustprogress nocallback nofree nosync nounwind readnone speculatable willreturn
declare float @llvm.maxnum.f32(float, float) #1

; Function Attrs: nocallback nofree nosync nounwind readnone speculatable willreturn
declare <2 x float> @llvm.maxnum.v2f32(<2 x float>, <2 x float>) #2

attributes #0 = { nofree nosync nounwind }
attributes #1 = { mustprogress nocallback nofree nosync nounwind readnone speculatable willreturn }
attributes #2 = { nocallback nofree nosync nounwind readnone speculatable willreturn }

!llvm.ident = !{!0}
!llvm.module.flags = !{!1, !2, !3, !4, !5}

!0 = !{!"Ubuntu clang version 14.0.6"}
!1 = !{i32 1, !"wchar_size", i32 4}
!2 = !{i32 7, !"PIC Level", i32 2}
!3 = !{i32 7, !"PIE Level", i32 2}
!4 = !{i32 7, !"uwtable", i32 1}
!5 = !{i32 7, !"frame-pointer", i32 2}
!6 = distinct !{!6, !7}
!7 = !{!"llvm.loop.unroll.disable"}
